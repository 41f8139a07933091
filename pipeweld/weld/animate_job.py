"""The animate job (``pipeweld animate``): play a weld in the browser with meshcat.

:func:`play_weld` starts meshcat's server on 127.0.0.1, builds the scene, waits for a
browser, plays the weld (once, or until Ctrl-C with ``loop``) and stops the server
whatever ends the run (Ctrl-C, SIGTERM, an error).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from pipeweld.animation.live_server import live_viewer, play, start_server, wait_for_browser
from pipeweld.config.job_config import Config
from pipeweld.weld.stages import Stages

Array = NDArray[np.float64]

#: A progress line each time this fraction of the weld time has played.
REPORT_EVERY = 0.1


def play_weld(
    cfg: Config, t: Array, q: Array, urdf: str | None, speed: float, frames: int,
    wait: float, open_browser: bool, loop: bool, stages: Stages,
) -> None:
    """Play the weld ``t`` [s], ``q`` (N, 6) of ``cfg`` in the browser; print its progress.

    Args:
        cfg: the configuration (the scene's pipe, floor, plinth).
        t: (N,) sample times [s].
        q: (N, 6) joint positions.
        urdf: the robot URDF (None: rendered from ``cfg``).
        speed: weld seconds per second of playback.
        frames: most frames played.
        wait: seconds to wait for a browser to open the URL before playing [s].
        open_browser: open the URL in the default browser.
        loop: play again and again until Ctrl-C.
        stages: runs the server and scene stages and prints the lines.
    """
    server = stages.stage("meshcat server", start_server)
    try:  # whatever ends the run from here on (Ctrl-C, SIGTERM, an error) stops the server
        viewer = stages.stage(
            "meshcat scene", live_viewer, cfg, t, q, urdf, speed, frames, False, server
        )
        shown = viewer.scene.frames
        weld_s, play_s = shown.weld_time[-1] - shown.weld_time[0], shown.playback_time[-1]
        stages.say(f"[pipeweld] meshcat viewer: {viewer.url}")
        if open_browser:
            import webbrowser

            webbrowser.open(viewer.url, new=2)
        if not wait_for_browser(viewer, wait):
            stages.say(f"[pipeweld] no browser opened the URL within {wait:g} s; playing anyway")
        stages.say(f"[pipeweld] weld time {weld_s:.1f} s plays in {play_s:.1f} s "
                   f"({speed:g}x, {shown.weld_time.size} frames)"
                   + ("; Ctrl-C stops" if loop else ""))
        last = [-1.0]

        def report(weld_time: float) -> None:
            if weld_time - last[0] >= REPORT_EVERY * weld_s or weld_time >= shown.weld_time[-1]:
                last[0] = weld_time
                stages.say(f"[pipeweld] weld time {weld_time:7.1f} s of {weld_s:.1f} s")

        play(viewer, loop=loop, on_frame=report)
    finally:
        server.stop()
