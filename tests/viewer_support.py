"""Shared helpers of the viewer tests (scene, frames, HTML, live server, browser).

The browser tests open pages in headless Chromium (Debian's chromium, driven by
Playwright). They skip only where no browser can be installed; with CI=true
they fail instead.
"""

from __future__ import annotations

import base64
import functools
import io
import json
import os
import re

import numpy as np
import pytest
import umsgpack

from pipeweld.config.job_config import Config
from tests.browser_support import CHROMIUM


def synthetic_q(t: np.ndarray, height: float = 3.45) -> np.ndarray:
    """A smooth made-up joint trajectory (N, 6), one slow cycle over t."""
    s = (t - t[0]) / (t[-1] - t[0])
    q = np.empty((t.size, 6))
    q[:, 0] = height
    q[:, 1] = 1.2 + 0.3 * np.sin(2 * np.pi * s)
    q[:, 2] = -1.0 + 0.4 * np.sin(2 * np.pi * s)
    q[:, 3] = -1.2 + 0.5 * np.cos(2 * np.pi * s)
    q[:, 4] = -1.5 + 2 * np.pi * s
    q[:, 5] = -0.5 + 0.3 * np.sin(4 * np.pi * s)
    return q


@functools.lru_cache(maxsize=2)
def planned_weld(cfg: Config) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The weld of ``cfg``, planned and timed (no dynamics): t [s], phi [rad], q.

    Cached: several test modules use the paper's weld, which takes seconds to plan.
    """
    from pipeweld.motion.time_law import time_law_from_config
    from pipeweld.motion.trajectory import joint_trajectory
    from pipeweld.planning.planner import plan_weld_path

    law = time_law_from_config(cfg)
    path = plan_weld_path(cfg)
    joints = joint_trajectory(path.joint_path, law, law.sample_times(cfg.weld.dt))
    return joints.t, joints.phi, joints.q


def decoded_commands(html: str) -> list[dict]:
    """The meshcat commands packed in an animation HTML, decoded with msgpack."""
    match = re.search(r"var commands = (\[.*?\]);", html, re.S)
    assert match is not None
    return [umsgpack.unpackb(base64.b64decode(c)) for c in json.loads(match.group(1))]


def browser_or_skip() -> None:
    """Skip the test when headless Chromium cannot run here (fail instead with CI=true)."""
    reason = None
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        reason = "the playwright package is not installed (pip install -e '.[dev]')"
    if reason is None and not os.path.exists(CHROMIUM):
        reason = f"no {CHROMIUM} (apt-get install chromium)"
    if reason is not None:
        if os.environ.get("CI", "").lower() == "true":
            pytest.fail(f"browser test cannot run in CI: {reason}")
        pytest.skip(reason)


def png_pixels(png: bytes) -> np.ndarray:
    """The RGB pixels (H, W, 3) of a PNG, as ints."""
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def colour_masks(img: np.ndarray) -> dict[str, np.ndarray]:
    """Pixels of the pipe's blue, the robot's orange and the bead's red."""
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return {
        "pipe": (b > 150) & (b - r > 80) & (b - g > 40),
        "robot": (r > 180) & (g > 90) & (g < 210) & (b < 90) & (r - g > 30),
        "bead": (r > 150) & (g < 70) & (b < 70),
    }
