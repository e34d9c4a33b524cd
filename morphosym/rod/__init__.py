"""The growing rod of §1.2: elastic deformation, pure and tip growth, walls, homeostasis.

One module per subsection: :mod:`~morphosym.rod.elastic` (§1.2, §1.2.1),
:mod:`~morphosym.rod.pure_tip_growth` (§1.2.2) and :mod:`~morphosym.rod.walls` (§1.2.4); the shared
laws and parameters in ``_common``. Each chapter result is a registered builder returning a
:class:`~morphosym.Derivation`; the public functions evaluate the numeric twins of those records, so
that no formula is written twice. The independent checks start from the model's primitive
statement: the growth ODE solved with scipy (or mpmath's Taylor integrator), the constitutive law
inverted by a bracketed root finder (or mpmath's ``findroot`` at 30 digits), the wall constraint,
and a Lagrangian simulation of the moving growth zone of (1.4).
"""

from __future__ import annotations

from . import elastic, pure_tip_growth, walls  # noqa: F401  (the records register on import)
from ._common import HOOKE as HOOKE
from ._common import LAWS
from ._common import NEO_HOOKEAN as NEO_HOOKEAN
from .elastic import neo_hookean_stretch
from .pure_tip_growth import tip_extension_rate, tip_length
from .walls import Homeostasis, homeostasis, homeostatic_stretch, walls_stress

__all__ = [
    "LAWS",
    "Homeostasis",
    "homeostasis",
    "homeostatic_stretch",
    "neo_hookean_stretch",
    "tip_extension_rate",
    "tip_length",
    "walls_stress",
]
