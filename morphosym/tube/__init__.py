"""The growing cylindrical tube (§1.4, morphosym's addition: the chapter's conclusion names it, its
text lacks it): residual stress in a grown bilayer, the opening-angle experiment, and buckling.

One module per part: :mod:`~morphosym.tube.layers` (one layer's closed forms, T.1–T.7),
:mod:`~morphosym.tube.bilayer` (the two-layer tube, :func:`bilayer`),
:mod:`~morphosym.tube.buckling` (Euler buckling, :func:`euler_buckling`, T.8 and T.9),
:mod:`~morphosym.tube.wilkes` (its closed form for the growth-free tube, T.8a) and
:mod:`~morphosym.tube.wrinkling` (circumferential wrinkling, mucosal folding: :func:`folding`) and
:mod:`~morphosym.tube.stroh` (the incremental equations of folding in Stroh form, T.12).
"""

from __future__ import annotations

from . import buckling, layers, limits, stroh, wilkes  # noqa: F401  (the records register on import)
from .bilayer import Bilayer, bilayer
from .buckling import euler_buckling
from .wrinkling import Folding, folding

__all__ = ["Bilayer", "Folding", "bilayer", "euler_buckling", "folding"]
