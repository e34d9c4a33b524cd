"""Independent numerics of the nutrient problems of §1.2.3 and §1.2.5, solved without closed forms.

The quasi-static nutrient boundary-value problems, D u'' = Q on a line and D (r² u')'/r² = Q in a
ball, are solved by Chebyshev collocation (spectrally accurate, fast enough to be solved anew at every
evaluation of a growth law), with the necrotic boundary found by bracketed root finding on the
zero-flux condition there; the one-shot profile checks use scipy's ``solve_bvp`` instead. The full
time-dependent problem (1.8) on the growing domain is solved by the method of lines in Lagrangian
coordinates. Nothing here evaluates a derived profile or front law.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache, cached_property
from typing import Any

import numpy as np

#: collocation points of the quasi-static solvers (the solutions are low-degree polynomials in the
#: variables used, so this is far more than enough; it is kept generous against round-off)
_NODES = 16


@cache
def _chebyshev(order: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Nodes cos(πj/N) on [-1, 1] (descending), the differentiation matrix and Clenshaw-Curtis weights."""
    j = np.arange(order + 1)
    nodes = np.cos(np.pi * j / order)
    c = np.where((j == 0) | (j == order), 2.0, 1.0) * (-1.0) ** j
    dx = nodes[:, None] - nodes[None, :]
    diff = np.outer(c, 1.0 / c) / (dx + np.eye(order + 1))
    diff -= np.diag(diff.sum(axis=1))
    theta = np.pi * j / order
    weights = np.zeros(order + 1)
    interior = np.ones(order - 1)
    inner = theta[1:-1]
    if order % 2 == 0:
        weights[0] = weights[order] = 1.0 / (order**2 - 1)
        for m in range(1, order // 2):
            interior -= 2.0 * np.cos(2 * m * inner) / (4 * m * m - 1)
        interior -= np.cos(order * inner) / (order**2 - 1)
    else:
        weights[0] = weights[order] = 1.0 / order**2
        for m in range(1, (order - 1) // 2 + 1):
            interior -= 2.0 * np.cos(2 * m * inner) / (4 * m * m - 1)
    weights[1:-1] = 2.0 * interior / order
    return nodes, diff, weights


def _collocate(
    left: float, right: float, source: Callable[[np.ndarray], np.ndarray], left_row: str, right_value: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Solve w'' = source(x) on [left, right]: w(right) = right_value and, at the left end,
    w'(left) = 0 (``left_row="flux"``) or w(left) = 0 (``"value"``). Returns nodes, w, w'."""
    nodes, diff, _ = _chebyshev(_NODES)
    scale = 2.0 / (right - left)
    x = left + (nodes + 1.0) / scale
    d1 = diff * scale
    matrix = d1 @ d1
    rhs = source(x).astype(float)
    matrix[0] = 0.0
    matrix[0, 0] = 1.0
    rhs[0] = right_value
    if left_row == "flux":
        matrix[-1] = d1[-1]
    else:
        matrix[-1] = 0.0
        matrix[-1, -1] = 1.0
    rhs[-1] = 0.0
    w = np.linalg.solve(matrix, rhs)
    return x, w, d1 @ w


@cache
def _gauss_legendre(points: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on [-1, 1], computed once per order (an eigenvalue problem
    that would otherwise be solved again at every evaluation of a growth law)."""
    nodes, weights = np.polynomial.legendre.leggauss(points)
    nodes.flags.writeable = weights.flags.writeable = False
    return nodes, weights


def _weights(left: float, right: float) -> np.ndarray:
    return _chebyshev(_NODES)[2] * (right - left) / 2.0


def _root(function: Callable[[float], float], low: float, high: float) -> float:
    from scipy.optimize import brentq

    return brentq(function, low, high, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)


@dataclass(frozen=True)
class NutrientState:
    """A quasi-static nutrient profile found numerically.

    Attributes
    ----------
    phase
        1 when the nutrient reaches the centre (u(0) >= 0 with zero flux there), 2 when a necrotic
        core has formed.
    necrotic
        Where the nutrient vanishes (0 in Phase 1): the necrotic boundary.
    nodes, values
        The collocation nodes on [necrotic, outer boundary] and u there.
    intake
        ∫ u along the line (1D) or along the radius (sphere), from 0 to the outer boundary.
    """

    phase: int
    necrotic: float
    nodes: np.ndarray
    values: np.ndarray
    intake: float
    #: the sphere's r u at the nodes, a polynomial (u itself has a 1/r part around a core)
    radial: np.ndarray | None = None

    @cached_property
    def _coefficients(self) -> np.ndarray:
        sampled = self.values if self.radial is None else self.radial
        return np.polynomial.chebyshev.chebfit(_chebyshev(_NODES)[0], sampled, _NODES)

    def _interpolant(self, where: np.ndarray) -> np.ndarray:
        xi = 2 * (where - self.nodes[-1]) / (self.nodes[0] - self.nodes[-1]) - 1
        return np.polynomial.chebyshev.chebval(xi, self._coefficients)

    def __call__(self, where: Any) -> Any:
        """u at ``where`` (0 inside the necrotic core), by polynomial interpolation of the nodes."""
        where = np.asarray(where, dtype=float)
        inside = self._interpolant(where)
        if self.radial is not None:
            # u = (r u)/r; at the centre (Phase 1 only) the limit is (r u)'(0), the node value
            safe = np.where(where > 0, where, 1.0)
            inside = np.where(where > 0, inside / safe, self.values[-1])
        return np.where(where < self.necrotic, 0.0, inside)

    def intake_below(self, where: Any) -> Any:
        """∫_0^where u: the integral of the interpolant (Clenshaw-Curtis at the outer boundary);
        for the sphere, ∫ (r u)/r by 64-point Gauss-Legendre, accurate however small the core."""
        where = np.asarray(where, dtype=float)
        if self.radial is not None:
            points, weights = _gauss_legendre(64)
            upper = np.maximum(where, self.necrotic)
            half = (upper - self.necrotic) / 2.0
            radii = self.necrotic + half[..., None] * (points + 1.0)
            values = self._interpolant(radii) / np.where(radii > 0, radii, 1.0)
            return (values * weights).sum(axis=-1) * half
        half = (self.nodes[0] - self.nodes[-1]) / 2.0
        antiderivative = np.polynomial.chebyshev.chebint(self._coefficients, lbnd=-1) * half
        xi = np.clip((where - self.nodes[-1]) / half - 1.0, -1.0, 1.0)
        return np.polynomial.chebyshev.chebval(xi, antiderivative)


def line_nutrient(length: float, D: float, Q: float, u0: float, phase: int | None = None) -> NutrientState:
    """Quasi-static nutrient on the line [0, length]: D u'' = Q, u(length) = u0.

    Phase 1: zero flux u'(0) = 0. Phase 2 (or when the Phase 1 solution would be negative at 0):
    u = u' = 0 at the unknown necrotic boundary, found by brentq on the flux there. ``phase`` forces
    one of the two (for a switch by an event); ``None`` lets the sign of u(0) decide.
    """

    def source(x: np.ndarray) -> np.ndarray:
        return np.full_like(x, Q / D)

    if phase in (None, 1):
        x, w, _ = _collocate(0.0, length, source, "flux", u0)
        if phase == 1 or w[-1] >= 0.0:
            return NutrientState(1, 0.0, x, w, float(_weights(0.0, length) @ w))

    def flux_at(boundary: float) -> float:
        return float(_collocate(boundary, length, source, "value", u0)[2][-1])

    # the flux at the necrotic boundary is negative when the boundary is too deep, positive too shallow
    low = 0.0
    if flux_at(low) >= 0.0:
        if phase == 2 and flux_at(low) <= 1e-9 * u0 / length:
            # forced Phase 2 at the crossover itself: the core has zero width
            x, w, _ = _collocate(0.0, length, source, "value", u0)
            return NutrientState(2, 0.0, x, w, float(_weights(0.0, length) @ w))
        raise ValueError(f"no necrotic core: the nutrient reaches the centre of a line of length {length!r}")
    high = length * (1 - 1e-15)
    boundary = _root(flux_at, low, high)
    x, w, _ = _collocate(boundary, length, source, "value", u0)
    return NutrientState(2, boundary, x, w, float(_weights(boundary, length) @ w))


def sphere_nutrient(radius: float, D: float, Q: float, Ub: float, phase: int | None = None) -> NutrientState:
    """Quasi-static nutrient in a ball of ``radius``: D (r² u')'/r² = Q, u(radius) = U_b.

    Solved for v = r u, for which the spherical operator is v'' = r Q/D: v(0) = 0 (u finite at the
    centre) while u(0) >= 0 (or when ``phase=1`` forces it); else a necrotic core where u = u' = 0
    at the unknown radius ρ, i.e. v(ρ) = 0 and v'(ρ) = 0, found by brentq on v'(ρ).
    """

    def source(r: np.ndarray) -> np.ndarray:
        return r * Q / D

    def state(phase_: int, boundary: float, r: np.ndarray, v: np.ndarray, dv: np.ndarray) -> NutrientState:
        u = np.empty_like(v)
        u[:-1] = v[:-1] / r[:-1]
        u[-1] = dv[-1] if boundary == 0.0 else v[-1] / r[-1]  # u(0) = v'(0)
        partial = NutrientState(phase_, boundary, r, u, 0.0, v)
        return NutrientState(phase_, boundary, r, u, float(partial.intake_below(radius)), v)

    r, v, dv = _collocate(0.0, radius, source, "value", radius * Ub)
    if phase == 1 or (phase is None and dv[-1] >= 0.0):
        return state(1, 0.0, r, v, dv)

    def flux_at(boundary: float) -> float:
        return float(_collocate(boundary, radius, source, "value", radius * Ub)[2][-1])

    if flux_at(1e-300) >= 0.0:
        # forced Phase 2 at the critical radius itself (round-off): the core has zero radius
        return state(2, 0.0, r, v, dv)
    boundary = _root(flux_at, 1e-300, radius * (1 - 1e-15))
    r, v, dv = _collocate(boundary, radius, source, "value", radius * Ub)
    return state(2, boundary, r, v, dv)


# ------------------------------------------------------------------------ the full problem (1.8)
@dataclass(frozen=True)
class FullProblem:
    """The time-dependent nutrient problem coupled to growth, solved by the method of lines.

    Attributes
    ----------
    t, front
        Sample times and the front position l(t) there, in the units of the closed form (lengths in
        a, time in 1/(κ u0)).
    epsilon
        The timescale ratio κ u0 a²/D: diffusion time over growth time.
    """

    t: np.ndarray
    front: np.ndarray
    epsilon: float


def _graded_mesh(length: float, cells: int, finest: float) -> np.ndarray:
    """Material points on [0, length], geometrically refined towards the front (the material there
    grows fastest: near the front the growth stretch grows like e^t)."""
    ratio_low, ratio_high = 1.0 + 1e-12, 2.0

    def last_cell(ratio: float) -> float:
        return length * (ratio - 1) / (ratio**cells - 1) - finest

    if last_cell(ratio_low) <= 0:
        return np.linspace(0.0, length, cells + 1)
    ratio = _root(last_cell, ratio_low, ratio_high)
    widths = finest * ratio ** np.arange(cells)
    return np.concatenate(([0.0], np.cumsum(widths[::-1])))[: cells + 1] * length / widths.sum()


def full_problem(
    l0: float, epsilon: float, t_end: float, times: np.ndarray, cells: int = 160, smoothing: float = 1e-6
) -> FullProblem:
    """Solve (1.8) with growth (1.6) on the growing domain, lengths in a, time in 1/(κ u0), u in u0.

    In these units (1.8) reads ε u_t = u_ss − 2 H(u) (Fick's law in the current configuration, no
    transport by the tissue, the uptake stopping where the nutrient is exhausted, smoothed over
    ``smoothing``), with u = 1 at the front s = l(t) and zero flux at s = 0. The tissue is tracked on
    material points S0 with current positions x(S0, t): ∂t x = ∫_0^x u ds, which is (1.6) with
    α = 1 (∂s/∂S0 = γ, ∂t γ = γ u). Nutrient values are carried by the material points, so the
    Eulerian u_t becomes u̇ − v u_s with v = ∂t x. Initially u = 1 throughout: the tumour is put
    into the bath. Stiff for small ε: BDF with a finite-difference Jacobian.
    """
    from scipy.integrate import solve_ivp

    reference = _graded_mesh(l0, cells, l0 * 1e-4)
    m = cells  # unknown u at points 0..m-1 (u_m = 1 at the front), positions of points 1..m

    def unpack(y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        u = np.concatenate((y[:m], np.ones((1, *y.shape[1:]))))
        x = np.concatenate((np.zeros((1, *y.shape[1:])), y[m:]))
        return u, x

    def rhs(_: float, y: np.ndarray) -> np.ndarray:
        u, x = unpack(y)
        h = np.diff(x, axis=0)
        living = np.clip(u, 0.0, None)
        cumulative = np.concatenate(
            (np.zeros((1, *y.shape[1:])), np.cumsum(0.5 * (living[1:] + living[:-1]) * h, axis=0))
        )
        velocity = cumulative  # ∂t x = ∫_0^x u ds
        slope = np.diff(u, axis=0) / h
        lap = np.empty_like(u[:m])
        lap[0] = 2.0 * slope[0] / h[0]  # zero flux at s = 0 (ghost point)
        lap[1:] = 2.0 * (slope[1:] - slope[:-1]) / (h[1:] + h[:-1])
        gradient = np.empty_like(u[:m])
        gradient[0] = 0.0
        gradient[1:] = (slope[1:] * h[:-1] + slope[:-1] * h[1:]) / (h[1:] + h[:-1])
        sink = 2.0 * np.clip(u[:m] / smoothing, 0.0, 1.0)
        du = (lap - sink) / epsilon + velocity[:m] * gradient
        return np.concatenate((du, velocity[1:]))

    y0 = np.concatenate((np.ones(m), reference[1:]))
    solution = solve_ivp(
        rhs, (0.0, t_end), y0, method="BDF", t_eval=times, rtol=1e-8, atol=1e-10, vectorized=True
    )
    if not solution.success:
        raise RuntimeError(f"full problem: solve_ivp failed: {solution.message}")
    return FullProblem(solution.t, solution.y[-1], epsilon)
