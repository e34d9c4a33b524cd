"""The house style of every figure morphosym draws (Fig 1.3, Fig 1.5 and the teaching plots).

One place for it: serif text in Computer Modern, as in the derivations document; sizes for a
journal's single column (3.4 in wide, 8 pt text); the Okabe-Ito palette, which stays distinct for
the common forms of colour blindness; closed forms drawn as lines and independent numerics as open
markers. Figures are built with matplotlib's object-oriented API (:class:`matplotlib.figure.Figure`)
inside :func:`matplotlib.rc_context`, so that drawing one never changes the caller's backend or
global settings: a notebook's inline backend shows each figure once, as the cell's value.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

_F = TypeVar("_F", bound=Callable[..., Any])

__all__ = ["COLUMN", "DOUBLE", "MARKERS", "PALETTE", "RC", "figure", "house_style", "styled"]

#: Okabe & Ito's colour-blind-safe palette (blue, vermilion, bluish green, reddish purple, orange, sky blue)
PALETTE = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000")
#: a journal's single column and full width, in inches
COLUMN, DOUBLE = 3.4, 7.0
#: the independent numerics: open markers in the colour of their closed form
MARKERS = {"marker": "o", "linestyle": "none", "fillstyle": "none", "markersize": 4.0}

RC: dict[str, Any] = {
    "font.family": "serif",
    "font.serif": ["cmr10", "DejaVu Serif"],
    "mathtext.fontset": "cm",
    "axes.formatter.use_mathtext": True,
    "axes.unicode_minus": True,
    "font.size": 8.0,
    "axes.titlesize": 8.5,
    "axes.labelsize": 8.0,
    "legend.fontsize": 6.5,
    "xtick.labelsize": 7.0,
    "ytick.labelsize": 7.0,
    "legend.frameon": True,
    "legend.framealpha": 0.9,
    "legend.edgecolor": "0.8",
    "lines.linewidth": 1.2,
    "axes.linewidth": 0.6,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.4,
    "axes.prop_cycle": __import__("cycler").cycler(color=PALETTE),
    "figure.dpi": 150,
    "savefig.dpi": 200,
    "savefig.bbox": "tight",
    "savefig.pad_inches": 0.02,
    "svg.hashsalt": "morphosym",
}


@contextmanager
def house_style() -> Iterator[None]:
    """The house style for the figures drawn inside the block, nothing changed outside it (Fig 1.3).

    Yields
    ------
    None
    """
    import matplotlib

    with matplotlib.rc_context(RC):
        yield


def figure(width: float = COLUMN, height: float = 2.4, rows: int = 1, columns: int = 1) -> tuple[Any, Any]:
    """A new figure and its axes in the house style, without pyplot (Fig 1.3, Fig 1.5).

    Parameters
    ----------
    width, height : float
        Size in inches (> 0); the default is one column.
    rows, columns : int
        The grid of axes (>= 1).

    Returns
    -------
    (matplotlib.figure.Figure, axes)
        The figure and its axes (an array when there is more than one).
    """
    from matplotlib.figure import Figure

    for name, value in (("width", width), ("height", height)):
        if not value > 0:
            raise ValueError(f"{name} must be > 0 inches, got {value!r}")
    for name, value in (("rows", rows), ("columns", columns)):
        if int(value) != value or value < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {value!r}")
    with house_style():
        fig = Figure(figsize=(width, height), layout="constrained")
        axes = fig.subplots(rows, columns)
    fig._repr_png_ = functools.partial(_png, fig)  # shown once, as a cell's value, under any backend
    return fig, axes


def _png(fig: Any) -> bytes:
    """The figure as PNG bytes in the house style: what a notebook displays."""
    import io

    buffer = io.BytesIO()
    with house_style():
        fig.savefig(buffer, format="png", dpi=110)
    return buffer.getvalue()


def styled(function: _F) -> _F:
    """Run ``function`` (a figure's drawing) entirely in the house style (Fig 1.3, Fig 1.5).

    Parameters
    ----------
    function : callable
        Draws and returns a figure.

    Returns
    -------
    callable
        The same function, wrapped in :func:`house_style`.
    """

    @functools.wraps(function)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        with house_style():
            return function(*args, **kwargs)

    return wrapper  # type: ignore[return-value]
