"""The grown bilayer tube in plane strain on felupe, against :func:`morphosym.tube.bilayer` (T.2, T.3,
T.7).

The ring's cross-section is meshed in polar coordinates (quadrilaterals, the interface on element
edges) and grown by G = γ_r e_R⊗e_R + γ_θ e_Θ⊗e_Θ + γ_z e_z⊗e_z at every quadrature point, each
layer with its own growth and modulus, in the mixed (u, p, J̄) form that does not lock. The intact
tube is a quarter ring with symmetry conditions on its two straight edges; the opened tube is a half
ring, symmetric about Θ = 0 and cut (traction-free) at Θ = π. Away from the cut, where the cut's
end effect has decayed (Saint-Venant), every radial line stays straight and turns by κΘ: the FE κ is
read off the material line Θ = π/2.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._numeric import positive_number as _positive
from ._block import solve
from ._engine import NotConverged, count, felupe, growth_mixed

__all__ = ["RingSolution", "ring"]


@dataclass(frozen=True)
class RingSolution:
    """A grown ring on felupe.

    Attributes
    ----------
    a : float
        The current inner radius (mean over the inner face's nodes).
    radius, hoop, radial, axial : ndarray
        Per cell: the current radius of its centre and its mean Cauchy stresses σ_θθ, σ_rr, σ_zz.
    row : ndarray
        Per cell: its radial index, 0 at the inner face.
    kappa : float
        The turn of the material line Θ = π/2 over π/2 (1 for the intact ring).
    straightness : float
        How far that line is from straight: its second singular value over its first.
    size : float
        The element size h: the longest cell edge in the reference ring.
    """

    a: float
    radius: np.ndarray
    hoop: np.ndarray
    radial: np.ndarray
    axial: np.ndarray
    row: np.ndarray
    kappa: float
    straightness: float
    size: float


def _mesh(fem: Any, A: float, H: float, B: float, radial: int, angular: int, span: float) -> Any:
    inner = min(max(1, round(radial * (H - A) / (B - A))), radial - 1)  # each layer at least one cell
    radii = np.concatenate([np.linspace(A, H, inner + 1), np.linspace(H, B, radial - inner + 1)[1:]])
    angles = np.linspace(0.0, span, angular + 1)
    R, T = np.meshgrid(radii, angles, indexing="ij")
    points = np.column_stack([(R * np.cos(T)).ravel(), (R * np.sin(T)).ravel()])
    index = np.arange(R.size).reshape(R.shape)
    cells = np.column_stack(
        [index[:-1, :-1].ravel(), index[1:, :-1].ravel(), index[1:, 1:].ravel(), index[:-1, 1:].ravel()]
    )
    return fem.Mesh(points, cells, "quad")


def _triple(name: str, value: Sequence[float]) -> tuple[float, float, float]:
    try:
        values = tuple(float(v) for v in value)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be three positive growth stretches (γ_r, γ_θ, γ_z)") from error
    if len(values) != 3 or not all(math.isfinite(v) and v > 0 for v in values):
        raise ValueError(f"{name} must be three positive growth stretches (γ_r, γ_θ, γ_z), got {value!r}")
    return values  # type: ignore[return-value]


def _direction(points: np.ndarray, current: np.ndarray, angle: float) -> tuple[float, float]:
    """The current direction angle of the reference radial line at ``angle`` and its straightness."""
    theta = np.arctan2(points[:, 1], points[:, 0])
    line = np.isclose(theta, angle, atol=1e-9)
    order = np.argsort(np.hypot(points[line, 0], points[line, 1]))
    chosen = current[line][order]
    _, singular, vectors = np.linalg.svd(chosen - chosen.mean(axis=0))
    direction = vectors[0] if np.dot(vectors[0], chosen[-1] - chosen[0]) > 0 else -vectors[0]
    return float(np.arctan2(direction[1], direction[0])), float(singular[1] / singular[0])


def _bounds(fem: Any, field: Any, points: np.ndarray, A: float, opened: bool) -> dict[str, Any]:
    on_axis = np.isclose(points[:, 1], 0.0) & (points[:, 0] > 0)
    bounds = {"symmetry": fem.Boundary(field[0], mask=on_axis, skip=(1, 0))}
    if opened:  # the cut face is free: only the translation along the axis is left to fix
        pin = on_axis & np.isclose(points[:, 0], A)
        bounds["pin"] = fem.Boundary(field[0], mask=pin, skip=(0, 1))
    else:
        bounds["edge"] = fem.Boundary(field[0], mask=np.isclose(points[:, 0], 0.0), skip=(0, 1))
    return bounds


@dataclass(frozen=True)
class _Ring:
    """The ring's mesh and the quantities at its quadrature points that both drivers use (the
    native material of :func:`ring` and the UMAT of ``export``): reference points X, the polar
    frame (c, s) = (cos Θ, sin Θ) and which points lie in the inner layer."""

    mesh: Any
    region: Any
    X: np.ndarray
    c: np.ndarray
    s: np.ndarray
    centre: np.ndarray
    in_inner: np.ndarray
    span: float
    angular: int
    radial: int


def _ring(fem: Any, A: float, H: float, B: float, radial: int, opened: bool) -> _Ring:
    """The quarter ring (or the half ring, cut open), 2·radial (4·radial) cells around."""
    span, angular = (math.pi, 4 * radial) if opened else (math.pi / 2, 2 * radial)
    mesh = _mesh(fem, A, H, B, radial, angular, span)
    region = fem.RegionQuad(mesh)
    X = fem.Field(region, dim=2, values=mesh.points).interpolate()
    R = np.hypot(X[0], X[1])
    centre = np.hypot(*mesh.points[mesh.cells].mean(axis=1).T)
    in_inner = np.broadcast_to(centre < H, R.shape)
    return _Ring(mesh, region, X, X[0] / R, X[1] / R, centre, in_inner, span, angular, radial)


def _growth(ring: _Ring, inner: Sequence[float], outer: Sequence[float], fraction: float) -> np.ndarray:
    """G at the quadrature points, ``fraction`` of the way from 1 to each layer's (γ_r, γ_θ, γ_z),
    in the Cartesian axes: shape (3, 3, points, cells)."""

    def part(i: int) -> np.ndarray:
        return np.where(ring.in_inner, 1 + fraction * (inner[i] - 1), 1 + fraction * (outer[i] - 1))

    c, s = ring.c, ring.s
    g_r, g_t, g_z = part(0), part(1), part(2)
    G = np.zeros((3, 3, *c.shape))
    G[0, 0] = g_r * c * c + g_t * s * s
    G[1, 1] = g_r * s * s + g_t * c * c
    G[0, 1] = G[1, 0] = (g_r - g_t) * c * s
    G[2, 2] = g_z
    return G


def _solution(ring: _Ring, field: Any, sigma: np.ndarray, A: float, B: float) -> RingSolution:
    """The cell averages of the polar stresses, the inner radius and the cut's direction of a solved
    ring (``sigma`` the Cauchy stress at the quadrature points)."""
    points = ring.mesh.points
    x = ring.X + field[0].interpolate()[:2]
    r = np.hypot(x[0], x[1])
    cc, ss = x[0] / r, x[1] / r
    hoop = ss * ss * sigma[0, 0] + cc * cc * sigma[1, 1] - 2 * ss * cc * sigma[0, 1]
    radial_stress = cc * cc * sigma[0, 0] + ss * ss * sigma[1, 1] + 2 * ss * cc * sigma[0, 1]
    current = points + field[0].values[:, :2]
    inner_face = np.isclose(np.hypot(points[:, 0], points[:, 1]), A)
    turn, straightness = _direction(points, current, math.pi / 2)
    radii = np.unique(np.round(np.hypot(points[:, 0], points[:, 1]), 12))
    h = max(float(np.max(np.diff(radii))), B * ring.span / ring.angular)  # the longest cell edge
    return RingSolution(
        a=float(np.mean(np.hypot(current[inner_face, 0], current[inner_face, 1]))),
        radius=r.mean(axis=0),
        hoop=hoop.mean(axis=0),
        radial=radial_stress.mean(axis=0),
        axial=sigma[2, 2].mean(axis=0),
        row=np.repeat(np.arange(ring.radial), ring.angular),
        kappa=turn / (math.pi / 2),
        straightness=straightness,
        size=float(h),
    )


def ring(
    A: float,
    H: float,
    B: float,
    inner: Sequence[float],
    outer: Sequence[float],
    mu_inner: float = 1.0,
    mu_outer: float = 1.0,
    bulk: float = 1e6,
    radial: int = 8,
    opened: bool = False,
    increments: int = 4,
) -> RingSolution:
    """The grown bilayer ring in plane strain on felupe, intact or cut open (T.2, T.3, T.7).

    Parameters
    ----------
    A, H, B : float
        Reference radii of the inner face, the interface and the outer face, 0 < A < H < B.
    inner, outer : three floats
        Each layer's growth (γ_r, γ_θ, γ_z), > 0.
    mu_inner, mu_outer : float
        Neo-Hookean shear moduli, > 0.
    bulk : float
        Bulk modulus, at least 100 times the larger µ.
    radial : int
        Cells across the wall, >= 2; the angular cells keep them near square (2·radial over the
        quarter ring, 4·radial over the half ring).
    opened : bool
        The intact quarter ring (False) or the half ring cut at Θ = π (True).
    increments : int
        Growth increments from G = 1, >= 1; doubled (to 64) where felupe's Newton fails.

    Returns
    -------
    RingSolution
    """
    fem = felupe()
    A_, H_, B_ = (_positive(name, value) for name, value in (("A", A), ("H", H), ("B", B)))
    if not A_ < H_ < B_:
        raise ValueError(f"the radii must satisfy 0 < A < H < B, got A={A!r}, H={H!r}, B={B!r}")
    grown = {"inner": _triple("inner", inner), "outer": _triple("outer", outer)}
    moduli = (_positive("mu_inner", mu_inner), _positive("mu_outer", mu_outer))
    radial = count("radial", radial, 2)
    if not isinstance(opened, (bool, np.bool_)):
        raise ValueError(f"opened must be True or False, got {opened!r}")
    increments = count("increments", increments, 1)
    geometry = _ring(fem, A_, H_, B_, radial, opened)
    scale = max(moduli)  # solved in units of the larger modulus
    mu = np.where(geometry.centre < H_, moduli[0], moduli[1])[None, :] / scale
    points = geometry.mesh.points
    growth_mixed(mu * scale, bulk, np.eye(3))  # validates bulk before any work
    ratio = float(bulk) / scale

    def growth(fraction: float) -> np.ndarray:
        return _growth(geometry, grown["inner"], grown["outer"], fraction)

    context = f"ring(A={A!r}, H={H!r}, B={B!r}, inner={inner!r}, outer={outer!r}, opened={opened!r})"
    while True:  # growth stepped in increments, halved where Newton fails, down to 1/64
        field = fem.FieldsMixed(geometry.region, n=3, planestrain=True)
        bounds = _bounds(fem, field, points, A_, opened)
        solid = fem.SolidBody(growth_mixed(mu, ratio, np.eye(3)), field)
        try:
            for fraction in np.linspace(0.0, 1.0, increments + 1)[1:]:
                solid.umat = growth_mixed(mu, ratio, growth(fraction))
                solve(fem, [solid], bounds, ratio, context)
            break
        except NotConverged:
            if increments >= 64:
                raise
            increments *= 2
    sigma = scale * solid.evaluate.cauchy_stress(field)
    return _solution(geometry, field, sigma, A_, B_)
