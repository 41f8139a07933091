"""Tests of tests.browser_support: the ``python -m tests.browser_support`` entry point.

chromium_page itself is exercised by the browser tests of the animation page
and of the live viewer (tests/test_animation_html.py, tests/test_meshcat_server.py).
"""

from __future__ import annotations

import pytest

from tests.browser_support import _main


@pytest.mark.parametrize("argv", [[], ["only.html"], ["a.html", "b.png", "1.0", "extra"]])
def test_main_prints_usage_and_exits_2_on_wrong_arguments(argv, capsys):
    assert _main(argv) == 2
    captured = capsys.readouterr()
    assert captured.err.startswith("usage: python -m tests.browser_support HTML PNG")
    assert captured.out == ""
