"""Independent models of the tumour between walls (§1.2.5), which the records of :mod:`.between_walls`
are checked against: a composite bar of random cells held between walls, in equilibrium by Newton's
method, and the layered tumour in dimensional variables, built from (1.22), the wall constraint and the
numeric nutrient BVP (never from the dimensionless closed forms).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping

import numpy as np

from .._numeric import solve_ivp_strict as _solve_ivp
from . import _nutrient
from ._layered import _stress_root

#: the dimensional setting of (1.32)'s check and of Fig 1.5's independent marks
_DIMENSIONAL = {"kappa": 0.7, "u0": 1.4, "a": 0.8, "magnitude": 2.0, "mu_n": 1.0, "mu_t": 1.0, "mu_h": 1.0}


def _wall_position(stretches: list[float], lengths: list[float]) -> float:
    """Current position of the wall: integration of ds/dS = α(S) through the layers, layer by layer."""
    position = 0.0
    for stretch, length in zip(stretches, lengths, strict=True):
        position = float(_solve_ivp(lambda _, y, c=stretch: [c], (0.0, length), [position]).y[0, -1])
    return position


def _bar_equilibrium(cells: list[tuple[float, float]], wall: float) -> np.ndarray:
    """The stretches of a composite bar between walls at 0 and ``wall``, by Newton on the nodes.

    ``cells`` are (grown length, modulus) in order from the centre; each cell stores the energy
    Δ W(α) with W'(α) = µ/3 (α² − 1/α), the Fig 1.5 law, and the bar minimises the total energy
    with both ends held. Nothing here assumes a uniform stress: it is what equilibrium produces.
    """
    widths = np.array([c[0] for c in cells])
    moduli = np.array([c[1] for c in cells])
    nodes = np.concatenate(([0.0], np.cumsum(widths) / widths.sum() * wall))
    for _ in range(100):
        stretch = np.diff(nodes) / widths
        force = moduli / 3 * (stretch**2 - 1 / stretch)
        stiffness = moduli / 3 * (2 * stretch + 1 / stretch**2) / widths
        gradient = force[:-1] - force[1:]  # ∂E/∂x_j at the interior nodes
        if np.max(np.abs(gradient)) <= 1e-14 * max(1.0, float(np.max(np.abs(force)))):
            break
        diagonal = stiffness[:-1] + stiffness[1:]
        off = -stiffness[1:-1]
        hessian = np.diag(diagonal) + np.diag(off, 1) + np.diag(off, -1)
        step = np.linalg.solve(hessian, -gradient)
        scale = 1.0
        while np.any(np.diff(nodes[1:-1] + scale * step, prepend=0.0, append=wall) <= 0):
            scale /= 2  # keep every cell's current length positive
        nodes[1:-1] += scale * step
        if np.max(np.abs(scale * step)) <= 1e-15 * wall:
            break  # converged to round-off
    else:
        raise RuntimeError("the bar's equilibrium did not converge")
    return np.diff(nodes) / widths


def _cells(rng: np.random.Generator, length: float, modulus: float, count: int) -> list[tuple[float, float]]:
    """A layer of grown length ``length`` cut into ``count`` cells of random widths."""
    widths = rng.uniform(0.5, 1.5, count)
    return [(float(w), modulus) for w in widths / widths.sum() * length]


def _dimensional_model(p: Mapping[str, float], times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The layered tumour in dimensional variables, built from (1.22), the layer constraint and the
    numeric nutrient BVP: σ from the wall constraint with the dimensional neo-Hookean laws
    σ = µ_i/3 (α² − 1/α) inverted by brentq, growth ∂t(grown length) = κ (1 − σ/σ*) H ∫_0^l u,
    the phase switched by the event l = a. Returns σ/abs(σ*) and l/a at ``times``·1/(κ u0)."""
    from .._numeric import invert_increasing

    kappa_, u0_, a_, star = p["kappa"], p["u0"], p["a"], -p["magnitude"]
    D_ = 1.3
    Q_ = 2 * D_ * u0_ / a_**2
    moduli = {key: p[f"mu_{key}"] * p["magnitude"] for key in "nth"}
    wall, healthy = p["d"] * a_, p["Lh"] * a_
    # the living rim's width, measured on the numeric free-boundary problem of a long line
    rim = 10 * a_ - _nutrient.line_nutrient(10 * a_, D_, Q_, u0_, phase=2).necrotic

    def stretch(key: str, stress: float) -> float:
        return invert_increasing(lambda x_: moduli[key] / 3 * (x_**2 - 1 / x_), stress)

    def bracket(constraint: Callable[[float], float]) -> float:
        return _stress_root(lambda m: constraint(m * p["magnitude"]), 0.0) * p["magnitude"]

    def stress1(grown: float) -> float:
        return bracket(lambda sg: grown * stretch("t", sg) + healthy * stretch("h", sg) - wall)

    def stress2(grown: float) -> float:
        return bracket(
            lambda sg: (
                stretch("n", sg) * (grown - rim / stretch("t", sg)) + rim + stretch("h", sg) * healthy - wall
            )
        )

    def factor(stress: float) -> float:
        ratio = 1 - stress / star
        return ratio if ratio > 0 else 0.0

    def phase1(_: float, y: np.ndarray) -> list[float]:
        sg = stress1(float(y[0]))
        front = stretch("t", sg) * float(y[0])
        return [kappa_ * factor(sg) * _nutrient.line_nutrient(front, D_, Q_, u0_, phase=1).intake]

    def phase2(_: float, y: np.ndarray) -> list[float]:
        sg = stress2(float(y[0]))
        front = stretch("n", sg) * (float(y[0]) - rim / stretch("t", sg)) + rim
        return [kappa_ * factor(sg) * _nutrient.line_nutrient(front, D_, Q_, u0_, phase=2).intake]

    def reaches(_: float, y: np.ndarray) -> float:
        return stretch("t", stress1(float(y[0]))) * float(y[0]) - a_

    reaches.terminal = True  # type: ignore[attr-defined]
    scale = 1 / (kappa_ * u0_)
    span = float(times[-1]) * scale
    first = _solve_ivp(phase1, (0.0, span), [p["L0"] * a_], events=reaches, dense_output=True, rtol=1e-11)
    switch = float(first.t_events[0][0]) if first.t_events[0].size else math.inf
    second = None
    if math.isfinite(switch):
        second = _solve_ivp(
            phase2,
            (switch, max(span, switch)),
            [float(first.y_events[0][0][0])],
            dense_output=True,
            rtol=1e-11,
        )
    stresses, fronts = [], []
    for time in times * scale:
        if time <= switch:
            grown = float(first.sol(time)[0])
            sg = stress1(grown)
            fronts.append(stretch("t", sg) * grown)
        else:
            grown = float(second.sol(time)[0])
            sg = stress2(grown)
            fronts.append(stretch("n", sg) * (grown - rim / stretch("t", sg)) + rim)
        stresses.append(sg)
    return np.array(stresses) / p["magnitude"], np.array(fronts) / a_
