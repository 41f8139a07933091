"""Figure files: the one resolution, the formats and the figure-to-bytes helper of pipeweld.

Every picture pipeweld writes (plots/*.png of the weld job, poses.png of ``pipeweld
plan``) is a ``matplotlib.figure.Figure`` built without pyplot and turned into file
contents here, at :data:`DPI`, so a PNG is exactly ``figsize * DPI`` pixels. The bytes
are the same from run to run: PDF and SVG carry no creation date and SVG ids use a
fixed salt.
"""

from __future__ import annotations

import io
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: Resolution of every raster figure pipeweld writes [dots per inch].
DPI = 100
#: File formats of the figures (matplotlib names).
FORMATS = ("png", "pdf", "svg")

# Metadata that would differ between runs (creation dates), removed.
_NO_DATE = {"png": None, "pdf": {"CreationDate": None}, "svg": {"Date": None}}
#: zlib level of the PNGs: 1 encodes a 1200 x 900 diagram in ~60 % of the time of
#: Pillow's default 6 for files ~8 % larger (the pixels are the same).
PNG_COMPRESS_LEVEL = 1


def new_figure(size: tuple[float, float]) -> Figure:
    """A figure of ``size`` [inch] at :data:`DPI`, with the Agg canvas (no pyplot, no display)."""
    # Here, not at the top: matplotlib ~0.4 s more on `pipeweld --help`.
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, dpi=DPI)
    FigureCanvasAgg(fig)
    return fig


def figure_bytes(fig: Figure, fmt: str = "png") -> bytes:
    """Render a figure to PNG, PDF or SVG file contents at :data:`DPI`.

    Args:
        fig: the figure (its own dpi is ignored; files are at :data:`DPI`).
        fmt: one of :data:`FORMATS`.

    Returns:
        The file's bytes, identical for identical figures.

    Raises:
        ValueError: on a format outside :data:`FORMATS` (callers validate user input first).
    """
    # Here, not at the top: matplotlib ~0.4 s more on `pipeweld --help`.
    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    if fmt not in FORMATS:
        raise ValueError(f"figure format {fmt!r} is not one of {FORMATS}")
    if not isinstance(fig.canvas, FigureCanvasAgg):
        FigureCanvasAgg(fig)
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.hashsalt": "pipeweld", "path.simplify": True}):
        png: dict[str, Any] = (
            {"pil_kwargs": {"compress_level": PNG_COMPRESS_LEVEL}} if fmt == "png" else {})
        fig.savefig(buf, format=fmt, dpi=DPI, metadata=_NO_DATE[fmt], **png)
    return buf.getvalue()
