"""A live meshcat viewer of the weld: a local server, the scene on it, frame-by-frame play.

:func:`start_server` starts meshcat's server bound to 127.0.0.1 only (meshcat
0.3.2 listens on all interfaces by default) in a subprocess that exits with its
parent; :func:`live_viewer` draws the weld scene (:func:`pipeweld.animation.scene.build_scene`)
on it (for Jupyter or ``pipeweld animate``); :func:`wait_for_browser` waits for a
browser to open it and :func:`play` drives it frame by frame in playback time.
"""

from __future__ import annotations

import contextlib
import io
import subprocess
import sys
import time
from collections.abc import Callable, Generator
from dataclasses import dataclass
from typing import IO, Any

import numpy as np
from numpy.typing import ArrayLike

from pipeweld.animation.frames import DEFAULT_SPEED, MAX_FRAMES
from pipeweld.animation.scene import ROOT, WeldScene, bead_node, build_scene, pose_robot
from pipeweld.config import Config
from pipeweld.exceptions import ModelError
from pipeweld.robot.visual_geometry import geometry_poses

#: Runs meshcat's server with its web server bound to 127.0.0.1 (meshcat 0.3.2
#: binds its ZeroMQ socket to 127.0.0.1 but calls ``app.listen(port)``, which
#: listens on every interface). The server exits when its parent process dies,
#: however it dies (Ctrl-C, SIGTERM, SIGKILL, a Jupyter kernel restart).
_SERVER_CODE = """
import os
import sys
import threading
import time
import tornado.web
_parent = os.getppid()
def _exit_with_parent():
    while os.getppid() == _parent:
        time.sleep(0.5)
    os._exit(0)
threading.Thread(target=_exit_with_parent, daemon=True).start()
_listen = tornado.web.Application.listen
def _listen_localhost(self, port, address="127.0.0.1", **kwargs):
    return _listen(self, port, address="127.0.0.1", **kwargs)
tornado.web.Application.listen = _listen_localhost
from meshcat.servers import zmqserver
sys.argv = ["meshcat-server"]
zmqserver.main()
"""


@dataclass(frozen=True)
class Server:
    """A meshcat server process listening on 127.0.0.1 only.

    Attributes:
        process: the server's ``subprocess.Popen``.
        zmq_url: where the visualizer sends commands (``tcp://127.0.0.1:PORT``).
        web_url: the page to open in a browser (``http://127.0.0.1:PORT/static/``).
    """

    process: subprocess.Popen[bytes]
    zmq_url: str
    web_url: str

    def stop(self, timeout: float = 5.0) -> None:
        """Terminate the server process (kill it after ``timeout`` [s]) and reap it."""
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        for stream in (self.process.stdout, self.process.stderr):
            if stream is not None:
                stream.close()


def _lines(
    process: subprocess.Popen[bytes], stream: IO[bytes] | None, timeout: float
) -> Generator[bytes, None, None]:
    """Yield the lines ``process`` writes on ``stream`` until ``timeout`` [s], its exit or EOF.

    ``stream`` must be unbuffered, so that ``select()`` sees every line not read yet;
    ``None`` (a stream that was not piped) yields nothing.
    """
    import selectors

    if stream is None:
        return

    deadline = time.monotonic() + max(timeout, 0.0)
    with selectors.DefaultSelector() as sel:
        sel.register(stream, selectors.EVENT_READ)
        while True:
            left = deadline - time.monotonic()
            if left <= 0.0 or process.poll() is not None:
                return
            if sel.select(timeout=min(left, 0.2)):
                line = stream.readline()
                if not line:
                    return
                yield line


def start_server(timeout: float = 30.0) -> Server:
    """Start meshcat's server on 127.0.0.1 in a subprocess and return its URLs.

    Raises:
        ModelError: when the server does not start within ``timeout`` [s].
    """
    proc = subprocess.Popen(
        [sys.executable, "-u", "-c", _SERVER_CODE],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,  # read by wait_for_browser; a few lines per connection
        stdin=subprocess.DEVNULL,
        bufsize=0,  # unbuffered: select() then sees every line that is not read yet
        start_new_session=True,  # Ctrl-C in a terminal reaches us, we stop the server
    )
    urls: dict[str, str] = {}
    with contextlib.closing(_lines(proc, proc.stdout, timeout)) as lines:
        for line in lines:
            key, _, value = line.decode("utf-8").strip().partition("=")
            if key in ("zmq_url", "web_url"):
                urls[key] = value
                if len(urls) == 2:
                    break
    server = Server(proc, urls.get("zmq_url", ""), urls.get("web_url", ""))
    if len(urls) < 2:
        server.stop()
        raise ModelError(f"the meshcat server did not start within {timeout} s")
    return server


@dataclass(frozen=True)
class LiveViewer:
    """A meshcat viewer on a local server with the weld scene drawn.

    Attributes:
        server: the server (stop it with :meth:`close`).
        vis: the ``meshcat.Visualizer``; in Jupyter, ``vis.jupyter_cell()`` shows it.
        scene: the weld scene drawn on it.
    """

    server: Server
    vis: Any
    scene: WeldScene

    @property
    def url(self) -> str:
        """The page to open in a browser."""
        return self.server.web_url

    def jupyter_cell(self, height: int = 500) -> Any:
        """An IPython HTML object showing the viewer in a notebook cell."""
        return self.vis.jupyter_cell(height=height)

    def close(self) -> None:
        """Stop the server."""
        self.server.stop()

    def __enter__(self) -> LiveViewer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def live_viewer(
    cfg: Config,
    t: ArrayLike,
    q: ArrayLike,
    urdf: str | None = None,
    speed: float = DEFAULT_SPEED,
    max_frames: int = MAX_FRAMES,
    animate_in_browser: bool = True,
) -> LiveViewer:
    """Start a local meshcat server, draw the weld on it and return the viewer (for Jupyter).

    With ``animate_in_browser`` the browser gets the animation with meshcat's
    scrubber (Open Controls > Animations); otherwise drive it with :func:`play`.
    Call ``.close()`` (or use it as a context manager) to stop the server.

    Example:
        >>> lv = live_viewer(cfg, traj.t, traj.q)  # doctest: +SKIP
        >>> lv.jupyter_cell()  # doctest: +SKIP
    """
    import meshcat

    server = start_server()
    try:
        with contextlib.redirect_stdout(io.StringIO()):  # meshcat prints the URL itself
            vis = meshcat.Visualizer(zmq_url=server.zmq_url)
        scene = build_scene(vis, cfg, t, q, urdf, speed, max_frames)
        if animate_in_browser:
            vis.set_animation(scene.animation, play=True, repetitions=1)
    except BaseException:
        server.stop()
        raise
    return LiveViewer(server, vis, scene)


def wait_for_browser(viewer: LiveViewer, timeout: float) -> bool:
    """Wait up to ``timeout`` [s] for a browser to open the viewer; True if one did.

    meshcat's server logs ``opened: ...`` on stderr for every new browser
    connection (its own ``wait`` command would block the server until one comes).
    """
    process = viewer.server.process
    with contextlib.closing(_lines(process, process.stderr, timeout)) as lines:
        return any(line.startswith(b"opened:") for line in lines)


def play(
    viewer: LiveViewer,
    loop: bool = False,
    on_frame: Callable[[float], None] | None = None,
    clock: Callable[[], float] = time.monotonic,
    sleep: Callable[[float], None] = time.sleep,
) -> int:
    """Play the weld on a live viewer, frame by frame in playback time.

    Args:
        viewer: from :func:`live_viewer` (with ``animate_in_browser=False``).
        loop: start again at the end until interrupted (Ctrl-C); else play once.
        on_frame: called with the weld time [s] of every frame shown.
        clock: monotonic clock [s].
        sleep: sleeps [s].

    Returns:
        The number of frames shown.
    """
    robot, bead, frames = viewer.scene.robot, viewer.scene.bead, viewer.scene.frames
    poses = geometry_poses(robot, frames.q)
    root = viewer.vis[ROOT]
    shown = 0
    while True:
        for k in range(bead.angle.size):
            bead_node(root, k).set_property("visible", False)
        visible = np.zeros(bead.angle.size, dtype=bool)
        start = clock()
        for f, tau in enumerate(frames.playback_time):
            delay = start + tau - clock()
            if delay > 0.0:
                sleep(delay)
            pose_robot(root, robot, poses[f], robot.moving)
            now = bead.appear_weld_time <= frames.weld_time[f]
            for k in np.flatnonzero(now & ~visible).tolist():
                bead_node(root, k).set_property("visible", True)
            visible |= now
            shown += 1
            if on_frame is not None:
                on_frame(float(frames.weld_time[f]))
        if not loop:
            return shown
