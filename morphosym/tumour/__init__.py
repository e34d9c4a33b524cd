"""Tumour growth driven by nutrient diffusion (§1.2.3) and the stress-coupled layered tumour (§1.2.5).

The chapter's toy models: a line (1D, :mod:`~morphosym.tumour.one_d`) or a ball (3D,
:mod:`~morphosym.tumour.sphere`) of tissue in a bath of nutrient, growing in proportion to its
nutrient intake; a necrotic core forms once the nutrient no longer reaches the centre; and a tumour
between walls whose growth is coupled to stress (:mod:`~morphosym.tumour.between_walls`). Each result is a
registered builder returning a :class:`~morphosym.Derivation`. The independent checks start from the
boundary-value problems themselves, solved numerically without the derived profiles
(:mod:`morphosym._nutrient`: Chebyshev collocation with the necrotic boundary found by root finding,
or scipy's ``solve_bvp``), from growth laws integrated with scipy with the phase switch as an event,
and from the full time-dependent problem solved by the method of lines.
"""

from __future__ import annotations

from . import between_walls, one_d, sphere  # noqa: F401  (the records register on import)
from ._layered import LayeredTumour, layered, neo_hookean_material
from .one_d import crossover_time, front_1d, timescale_study
from .sphere import sphere_critical_radius, sphere_growth_rate, sphere_necrotic_radius, sphere_rim_thickness

__all__ = [
    "LayeredTumour",
    "crossover_time",
    "front_1d",
    "layered",
    "neo_hookean_material",
    "sphere_critical_radius",
    "sphere_growth_rate",
    "sphere_necrotic_radius",
    "sphere_rim_thickness",
    "timescale_study",
]
