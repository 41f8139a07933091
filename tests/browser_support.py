"""Headless Chromium for the weld animation: open a page, screenshot an animation.html.

:func:`chromium_page` opens a URL in Debian's headless Chromium, driven by
Playwright (a dev extra; ``playwright install`` is not needed);
:func:`screenshot_html` screenshots a page written by
:func:`pipeweld.animation.html_page.write_animation` at a weld time.
``python -m tests.browser_support HTML PNG [WELD_TIME]`` does the same from a shell.
"""

from __future__ import annotations

import contextlib
import sys
from typing import Any

#: Flags that headless Chromium needs here (no GPU, no sandbox as root, no network).
CHROMIUM_ARGS = (
    "--no-sandbox",
    "--disable-gpu",
    "--use-angle=swiftshader",
    "--disable-background-networking",
    "--no-first-run",
    "--disable-component-update",
    "--disable-sync",
)
CHROMIUM = "/usr/bin/chromium"


@contextlib.contextmanager
def chromium_page(url: str, width: int = 1280, height: int = 800, executable: str = CHROMIUM):
    """Open ``url`` in headless Chromium (Playwright, a fresh profile) and yield the page.

    Needs the ``playwright`` Python package (a dev extra) and Debian's chromium;
    ``playwright install`` is not needed.
    """
    import tempfile

    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw, tempfile.TemporaryDirectory(prefix="pipeweld-chromium-") as prof:
        context = pw.chromium.launch_persistent_context(
            prof,
            executable_path=executable,
            headless=True,
            args=list(CHROMIUM_ARGS),
            viewport={"width": width, "height": height},
        )
        try:
            page = context.new_page()
            page.goto(url)
            yield page
        finally:
            context.close()


def screenshot_html(html_path: Any, png_path: Any, weld_time: float | None = None) -> bytes:
    """Screenshot an animation HTML file at a weld time [s] (default: three quarters).

    Returns:
        The PNG bytes (also written to ``png_path`` atomically when it is not None).
    """
    from pathlib import Path

    from pipeweld.outputs.atomic import atomic_write_bytes

    with chromium_page(Path(html_path).resolve().as_uri()) as page:
        page.wait_for_function("window.pipeweld !== undefined")
        if weld_time is None:
            weld_time = page.evaluate(
                "window.pipeweld.weld_start + 0.75 * (window.pipeweld.weld_end"
                " - window.pipeweld.weld_start)"
            )
        page.evaluate(f"window.pipeweld.seek({float(weld_time)!r})")
        page.wait_for_timeout(500)
        png = page.screenshot()
    if png_path is not None:
        atomic_write_bytes(png_path, png)
    return png


def _main(argv: list[str] | None = None) -> int:
    """``python -m tests.browser_support HTML PNG [WELD_TIME]``: screenshot an animation.html."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) not in (2, 3):
        print("usage: python -m tests.browser_support HTML PNG [WELD_TIME_S]", file=sys.stderr)
        return 2
    screenshot_html(args[0], args[1], float(args[2]) if len(args) == 3 else None)
    print(f"wrote {args[1]}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(_main())
