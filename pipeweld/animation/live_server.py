"""A live meshcat viewer of the weld: a local server, the scene on it, frame-by-frame play.

:func:`start_server` starts meshcat's server bound to 127.0.0.1 only (meshcat
0.3.2 listens on all interfaces by default) in a subprocess that exits with its
parent; :func:`live_viewer` draws the weld scene (:func:`pipeweld.animation.scene.build_scene`)
on it (for Jupyter or ``pipeweld animate``); :func:`wait_for_browser` waits for a
browser to open it and :func:`play` drives it frame by frame in playback time.

Stopping: the server runs in a session of its own, so Ctrl-C in a terminal reaches
only the process that drives it. There, SIGINT (and SIGTERM, which ``pipeweld
animate`` raises as an exception too) interrupts whatever runs at that moment (the
server's start, the scene being sent, the wait for a browser, a frame, the loop's
rewind); the server is stopped on the way out (:meth:`Server.stop` waits for it),
so no server process outlives the run. :func:`start_server` holds the two signals
back while it forks the server, so that none is lost between the fork and the
handle. Nothing here changes how SIGINT is disposed of: a process started with
SIGINT ignored (``nohup``, ``cmd &`` in a script) keeps ignoring it, by the Unix
convention, and stops on SIGTERM. Should the driving process die before it can
stop the server (SIGKILL), the server notices within 0.5 s that its parent is
gone and exits.
"""

from __future__ import annotations

import contextlib
import io
import os
import selectors
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Generator
from dataclasses import dataclass
from typing import IO, TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from pipeweld.animation.frames import DEFAULT_SPEED, MAX_FRAMES
from pipeweld.animation.scene import ROOT, WeldScene, bead_node, build_scene, pose_robot
from pipeweld.config.job_config import Config
from pipeweld.exceptions import ModelError
from pipeweld.robot.visual_geometry import geometry_poses

if TYPE_CHECKING:
    from meshcat import Visualizer

#: Runs meshcat's server with its web server bound to 127.0.0.1 (meshcat 0.3.2
#: binds its ZeroMQ socket to 127.0.0.1 but calls ``app.listen(port)``, which
#: listens on every interface). The server exits when its parent process dies,
#: however it dies (Ctrl-C, SIGTERM, SIGKILL, a Jupyter kernel restart), even
#: before the server got going (the parent passes its pid as ``argv[1]``, and the
#: watch starts before the slow imports).
_SERVER_CODE = """
import os
import sys
import threading
import time
_parent = int(sys.argv[1])
def _exit_with_parent():
    while os.getppid() == _parent:
        time.sleep(0.5)
    os._exit(0)
threading.Thread(target=_exit_with_parent, daemon=True).start()
import tornado.web
_listen = tornado.web.Application.listen
def _listen_localhost(self, port, address="127.0.0.1", **kwargs):
    return _listen(self, port, address="127.0.0.1", **kwargs)
tornado.web.Application.listen = _listen_localhost
from meshcat.servers import zmqserver
sys.argv = ["meshcat-server"]
zmqserver.main()
"""


class _HeldSignals:
    """Ctrl-C and SIGTERM held back while a child process is forked, then raised.

    ``Popen`` returns no handle when a signal's exception interrupts it after the
    fork, so the child would run on with nobody to stop it. While held, the
    Python-level handlers of SIGINT and SIGTERM (``KeyboardInterrupt``, pipeweld's
    SIGTERM) only note the signal; :meth:`release` puts them back and runs the
    noted ones. An ignored or default disposition is left alone (an inherited
    ignore stays ignored), and outside the main thread, where Python runs no
    signal handler, nothing is held.
    """

    def __init__(self) -> None:
        self.previous: dict[int, Callable[[int, Any], Any]] = {}
        self.noted: list[tuple[int, Any]] = []
        self.released = False
        if threading.current_thread() is not threading.main_thread():
            return
        try:
            for signum in (signal.SIGINT, signal.SIGTERM):
                handler = signal.getsignal(signum)
                if callable(handler):
                    self.previous[signum] = handler
                    signal.signal(signum, self._note)
        except BaseException:  # the other signal came first: hold none
            self.release()
            raise

    def _note(self, signum: int, frame: Any) -> None:
        if self.released:  # a signal in the middle of release: as if never held
            self.previous[signum](signum, frame)
        else:
            self.noted.append((signum, frame))

    def release(self) -> None:
        """Put the handlers back, then run those of the signals noted meanwhile (may raise)."""
        self.released = True
        for signum, handler in self.previous.items():
            signal.signal(signum, handler)
        for signum, frame in self.noted:
            self.previous[signum](signum, frame)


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

    Args:
        timeout: how long to wait for the server to print its URLs [s].

    Raises:
        ModelError: when the server does not start within ``timeout`` [s].
        KeyboardInterrupt: Ctrl-C (or SIGTERM in ``pipeweld animate``) while the
            server starts; the server is stopped first.
    """
    held = _HeldSignals()
    try:
        proc = subprocess.Popen(
            [sys.executable, "-u", "-c", _SERVER_CODE, str(os.getpid())],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,  # read by wait_for_browser; a few lines per connection
            stdin=subprocess.DEVNULL,
            bufsize=0,  # unbuffered: select() then sees every line that is not read yet
            start_new_session=True,  # Ctrl-C in a terminal reaches us, we stop the server
        )
    except BaseException:
        held.release()
        raise
    urls: dict[str, str] = {}
    try:
        held.release()  # a Ctrl-C or SIGTERM of the fork raises here, the server ours to stop
        with contextlib.closing(_lines(proc, proc.stdout, timeout)) as lines:
            for line in lines:
                key, _, value = line.decode("utf-8").strip().partition("=")
                if key in ("zmq_url", "web_url"):
                    urls[key] = value
                    if len(urls) == 2:
                        break
    except BaseException:  # Ctrl-C or SIGTERM while it starts: leave no server behind
        Server(proc, "", "").stop()
        raise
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
    vis: Visualizer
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
    server: Server | None = None,
) -> LiveViewer:
    """Start a local meshcat server, draw the weld on it and return the viewer (for Jupyter).

    With ``animate_in_browser`` the browser gets the animation with meshcat's
    scrubber (Open Controls > Animations); otherwise drive it with :func:`play`.
    Call ``.close()`` (or use it as a context manager) to stop the server.

    Args:
        cfg: the configuration (pipe, seam, link lengths).
        t: (N,) weld times [s].
        q: (N, 6) joint positions [m, rad].
        urdf: robot URDF text; ``None`` renders it from ``cfg``.
        speed: weld seconds per playback second.
        max_frames: most animation frames.
        animate_in_browser: send meshcat's own animation (play in the browser).
        server: a server from :func:`start_server` to draw on (``pipeweld animate``
            starts it as a stage of its own); ``None`` starts one. Either way the
            viewer owns it from this call on: an error or an interrupt while the
            scene is drawn stops it, and so does ``.close()``.

    Example:
        >>> lv = live_viewer(cfg, traj.t, traj.q)  # doctest: +SKIP
        >>> lv.jupyter_cell()  # doctest: +SKIP
    """
    if server is None:
        server = start_server()
    try:
        # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
        import meshcat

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
