"""§1.2.5, the tumour between walls coupled to stress, Fig 1.5: (1.22)-(1.32) and layered()."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import sympy as sp

from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._derivation import unevaluated_eq as _eq
from .._numeric import Constraint, Parameter
from .._numeric import solve_ivp_strict as _solve_ivp
from ..symbols import (
    _FRONT_DIM,
    _LENGTH,
    _MAGNITUDE,
    _RATE_DIM,
    _X_DIM,
    L0,
    S0,
    L,
    L_h,
    L_n,
    L_t,
    S,
    a,
    alpha,
    alpha_h,
    alpha_h_star,
    alpha_n,
    alpha_t,
    gamma,
    gamma_dot,
    kappa,
    l,
    l_of,
    n,
    s,
    sigma,
    sigma_star,
    t,
    u,
    u0,
    u_of,
    x,
)
from ..symbols import L_of as _L_of
from ..symbols import U_dim as _U_DIM
from ..symbols import d as d_wall
from . import _nutrient
from ._common import _INF, _SLACK, P_alpha, P_gamma, P_l, P_u, P_x
from ._walls_model import _DIMENSIONAL, _bar_equilibrium, _cells, _dimensional_model
from .one_d import _PHASE1, _PHASE2

# ===================================================================== §1.2.5 the layered tumour
P_n = Parameter.of(n)
P_L = Parameter(L, 0, _INF, meaning="grown reference length of the tumour L > 0")
P_Ln = Parameter.of(L_n)
P_Lh = Parameter.of(L_h)
P_d = Parameter.of(d_wall)
P_at = Parameter.of(alpha_t)
P_an = Parameter.of(alpha_n)
P_ah = Parameter.of(alpha_h)
P_ahs = Parameter.of(alpha_h_star)

_LAW_22 = kappa * alpha * gamma * _U_DIM * (1 - sigma / sigma_star) * sp.Heaviside(1 - sigma / sigma_star)
_STOP = (1 + n) * sp.Heaviside(1 + n)


def _length_steps(first: int, layers: tuple[tuple[str, sp.Symbol, sp.Symbol], ...]) -> tuple[Step, ...]:
    """Premises: the layers fill the space up to the wall, each of current length ∫ α dS over its
    reference length (a uniform stretch: the stress is uniform in 1D); then d as the sum of α L. The
    steps are numbered from ``first``."""
    lengths = [_LENGTH[name] for name, _, _ in layers]
    fill = Step(sp.Eq(d_wall, sp.Add(*lengths)), "the layers fill the space up to the wall", premise=True)
    each = tuple(
        Step(
            sp.Eq(_LENGTH[name], sp.Integral(stretch, (S, 0, reference))),
            f"the current length of the {word} layer: its stretch α = ∂s/∂S over its reference length",
            premise=True,
        )
        for (name, stretch, reference), word in zip(
            layers, [{"n": "necrotic", "t": "tumorous", "h": "healthy"}[n] for n, _, _ in layers], strict=True
        )
    )
    total = Step(
        sp.Eq(d_wall, sp.Add(*(stretch * reference for _, stretch, reference in layers))),
        "the stretches are uniform (the stress is), so each integral is α L",
        using=(
            (d_wall, sp.Add(*lengths)),
            *((_LENGTH[name], sp.Integral(alpha_i, (S, 0, length))) for name, alpha_i, length in layers),
        ),
        by=tuple(range(first, first + len(layers) + 1)),
        op="integrate",
    )
    return (fill, *each, total)


def _intake_steps() -> tuple[Step, ...]:
    """Steps 1–4 of (1.27) and (1.29): ∂t L = H(1 + n)(1 + n) ∫_0^l u dx from (1.24)."""
    uptake = sp.Integral(alpha * gamma * u, (S0, 0, L0))
    current = sp.Integral(u_of(x), (x, 0, l))
    total = sp.Derivative(_L_of(t), t)
    return (
        Step(
            sp.Eq(total, sp.Integral(gamma_dot, (S0, 0, L0))),
            "the grown length is L = ∫ γ dS0 over the fixed initial length L0: ∂t L = ∫ ∂tγ dS0",
            premise=True,
        ),
        Step(
            sp.Eq(total, _STOP * uptake),
            "(1.24); in 1D the stress n is uniform, so H(1 + n)(1 + n) leaves the integral",
            using=((total, sp.Integral(gamma_dot, (S0, 0, L0))), (gamma_dot, alpha * gamma * u * _STOP)),
            by=(1, "1.24"),
        ),
        Step(
            sp.Eq(uptake, current),
            "α γ dS0 = (∂s/∂S)(∂S/∂S0) dS0 = dx: the current position x runs from 0 to the front l",
            premise=True,
        ),
        Step(
            sp.Eq(total, _STOP * current),
            "so the grown length gains the nutrient taken up between the centre and the front",
            using=((total, _STOP * uptake), (uptake, current)),
            by=(2, 3),
        ),
    )


#: (1.12) in the dimensional variables U, x̂, l̂
_PROFILE2_DIM = sp.Piecewise(
    (u0, _X_DIM > _FRONT_DIM),
    (_PHASE2.subs({x: _X_DIM, l: _FRONT_DIM}, simultaneous=True), _X_DIM >= _FRONT_DIM - a),
    (0, True),
)
_DIMLESS_SPACE = {"u0": (0.1, 3.0), "kappa": (0.1, 3.0), "magnitude": (0.1, 10.0)}


def _histories(p: Mapping[str, float]) -> tuple[Callable[[float], float], ...]:
    """Prescribed histories in dimensionless time τ: the stress n(τ) (crossing −1), u(τ), α(τ)."""
    return (
        lambda tau: p["n0"] + p["n1"] * math.sin(tau),
        lambda tau: 0.5 + 0.3 * math.cos(2 * tau),
        lambda tau: 0.8 + 0.1 * math.sin(3 * tau),
    )


def _run_dimensionless_law(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    kappa_, u0_, magnitude = p["kappa"], p["u0"], p["magnitude"]
    stress, nutrient, stretch = _histories(p)
    span = 4.0  # in units of 1/(κ u0)
    taus = np.linspace(0.0, span, 9)

    def dimensional(time: float, y: np.ndarray) -> list[float]:
        # (1.22) itself, in dimensional time, stress and nutrient, with σ* = −|σ*| < 0
        tau = kappa_ * u0_ * time
        sigma_, concentration, star = stress(tau) * magnitude, u0_ * nutrient(tau), -magnitude
        ratio = 1 - sigma_ / star
        return [kappa_ * stretch(tau) * y[0] * concentration * ratio * (1.0 if ratio > 0 else 0.0)]

    def scaled(tau: float, y: np.ndarray) -> list[float]:
        return [d.twin(alpha=stretch(tau), gamma=float(y[0]), u=nutrient(tau), n=stress(tau))]

    # the stop H(1 + n) is a kink where n(τ) = −1: integrate smooth pieces between the crossings
    crossings = []
    ratio = (-1 - p["n0"]) / p["n1"]
    if abs(ratio) <= 1:
        first = math.asin(ratio)
        for base in (first, math.pi - first):
            crossings += [base + 2 * math.pi * j for j in range(-1, 3) if 0 < base + 2 * math.pi * j < span]
    edges = sorted({0.0, span, *crossings})

    def pieces(rhs: Callable[[float, np.ndarray], list[float]], scale: float) -> np.ndarray:
        state, values = 1.0, []
        for start, stop in itertools.pairwise(edges):
            inside = [tau for tau in taus if start <= tau <= stop and (tau > start or start == 0.0)]
            run = _solve_ivp(rhs, (start / scale, stop / scale), [state], dense_output=True)
            values += [float(run.sol(tau / scale)[0]) for tau in inside]
            state = float(run.y[0, -1])
        return np.array(values)

    return pieces(scaled, 1.0), pieces(dimensional, kappa_ * u0_)


@chapter.register("1.22")
def stress_growth_law() -> Derivation:
    """Growth law with a homeostatic stop, ∂t γ = κ α γ u (1 − σ/σ*) H(1 − σ/σ*) (1.22)."""
    ratio = 1 - sigma / sigma_star
    law = sp.Eq(gamma_dot, kappa * alpha * gamma * u * ratio * sp.Heaviside(ratio))
    return Derivation(
        title="Layered tumour: growth stopped at the homeostatic stress",
        section="1.2.5",
        assumptions=(
            "1D, no distributed load: the stress σ is uniform along necrotic, tumorous and healthy layers.",
            "Each tissue has a monotone constitutive law, inverted as α_n(σ), α_t(σ), α_h(σ).",
            "The healthy layer is held by a fixed wall at distance d from the tumour's centre.",
        ),
        steps=(Step(law, "(1.7) modified: growth slows as σ nears σ* and stops beyond it", premise=True),),
        result=law,
        printed=law,
        verdict="definition",
    )


@chapter.register("1.23")
def layered_scalings() -> Derivation:
    """Dimensionless variables: t = t*/(κ u0), lengths in a, σ = n abs(σ*), u = u0 u* (1.23)."""
    relation = sp.Eq(sigma, n * _MAGNITUDE)
    return Derivation(
        title="Layered tumour: the dimensionless variables",
        section="1.2.5",
        assumptions=(
            "t = t*/(κ u0); l = a l*, L = a L*, L0 = a L0*, ℓ = a ℓ*; σ = n |σ*|; u = u0 u*.",
            "The stars are dropped afterwards.",
        ),
        steps=(Step(relation, "the stress scale is the homeostatic stress", premise=True),),
        result=relation,
        printed=relation,
        verdict="definition",
        note="The extraction garbles the list (1.23); read from the text and from (1.24)–(1.31).",
    )


@chapter.register("1.24")
def dimensionless_growth_law() -> Derivation:
    """Dimensionless growth law ∂t γ = α γ u (1 + n) H(1 + n), for σ* < 0 (1.24)."""
    ratio = 1 - sigma / sigma_star
    return Derivation(
        title="Layered tumour: the dimensionless growth law",
        section="1.2.5",
        assumptions=("(1.22) in the variables (1.23), with a compressive homeostatic stress σ* < 0.",),
        steps=(
            Step(
                sp.Eq(_RATE_DIM, _LAW_22),
                "(1.22) in the dimensional variables: the rate ∂γ/∂t̂ in dimensional time, the nutrient U",
                premise=True,
            ),
            Step(
                sp.Eq(_RATE_DIM, kappa * u0 * gamma_dot),
                "time in units of 1/(κ u0) (1.23): ∂γ/∂t̂ = κ u0 ∂γ/∂t",
                premise=True,
            ),
            Step(sp.Eq(_U_DIM, u0 * u), "the nutrient in units of u0 (1.23)", premise=True),
            Step(
                sp.Eq(sigma_star, -_MAGNITUDE),
                "a compressive homeostatic stress, σ* = −|σ*| < 0",
                premise=True,
            ),
            Step(
                _eq(ratio, 1 + n),
                "with σ = n |σ*| (1.23): 1 − σ/σ* = 1 + n",
                using=((sigma, n * _MAGNITUDE), (sigma_star, -_MAGNITUDE)),
                by=("1.23", 4),
            ),
            Step(
                sp.Eq(gamma_dot, alpha * gamma * u * _STOP),
                "so (1.22) in the variables (1.23) reads",
                using=(
                    (gamma_dot, _RATE_DIM / (kappa * u0)),
                    (_RATE_DIM, _LAW_22),
                    (_U_DIM, u0 * u),
                    (ratio, 1 + n),
                ),
                spot={n: (-1.25, -0.75)},  # around the stop n = −1, where H(1 + n) switches
                by=(2, 1, 3, 5),
            ),
        ),
        result=sp.Eq(gamma_dot, alpha * gamma * u * _STOP),
        printed=sp.Eq(gamma_dot, alpha * gamma * u * _STOP),
        verdict="agrees",
        note="Holds for σ* < 0 only (the case of Fig 1.5); for σ* > 0 the factor is (1 − n) H(1 − n).",
        parameters=(P_alpha, P_gamma, P_u, P_n),
        checks=(
            _check(
                "SciPy ODE integration of (1.22) in dimensional time, stress and nutrient (σ* < 0), "
                "against SciPy ODE integration of "
                "the record in the variables (1.23), along prescribed histories n(τ), u(τ), α(τ)",
                _run_dimensionless_law,
                {**_DIMLESS_SPACE, "n0": (-1.2, 1.0), "n1": (0.1, 0.8)},
                extra=({"u0": 1.3, "kappa": 0.6, "magnitude": 2.5, "n0": -0.8, "n1": 0.6},),
                tolerance=1e-9,
            ),
        ),
    )


def _unit_state(length: float, phase: int | None = None) -> _nutrient.NutrientState:
    """The numeric nutrient in the units of (1.23): a = 1, u0 = 1 (D = 1, Q = 2)."""
    return _nutrient.line_nutrient(length, 1.0, 2.0, 1.0, phase)


def _run_unit_profile1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    where = np.linspace(0.0, 1.4 * p["l"], 12)
    state = _unit_state(p["l"], phase=1)
    return d.twin(x=where, l=p["l"]), np.where(where > p["l"], 1.0, state(np.minimum(where, p["l"])))


@chapter.register("1.25")
def dimensionless_profile1() -> Derivation:
    """Dimensionless Phase 1 profile u = x² + 1 − l² for x ≤ l (1.25)."""
    profile = x**2 + 1 - l**2
    return Derivation(
        title="Layered tumour, Phase 1: the dimensionless nutrient profile",
        section="1.2.5",
        assumptions=("(1.9) in the variables (1.23).",),
        steps=(
            Step(
                sp.Eq(_U_DIM, sp.Piecewise((u0, s > _FRONT_DIM), (_PHASE1.subs(l, _FRONT_DIM), True))),
                "(1.9) in the dimensional variables: the nutrient U at the position s, the front l̂",
                premise=True,
            ),
            Step(sp.Eq(s, a * x), "positions in units of the permeation length a (1.23)", premise=True),
            Step(sp.Eq(_FRONT_DIM, a * l), "and so the front, l̂ = a l", premise=True),
            Step(sp.Eq(_U_DIM, u0 * u), "the nutrient in units of u0 (1.23)", premise=True),
            Step(
                sp.Eq(u, sp.Piecewise((1, x > l), (profile, True))),
                "the bath (u = 1) outside the front, the profile u = x² + 1 − l² inside",
                using=(
                    (u, _U_DIM / u0),
                    (_U_DIM, sp.Piecewise((u0, s > _FRONT_DIM), (_PHASE1.subs(l, _FRONT_DIM), True))),
                    (s, a * x),
                    (_FRONT_DIM, a * l),
                ),
                by=(4, 1, 2, 3),
            ),
        ),
        result=sp.Eq(u, sp.Piecewise((1, x > l), (profile, True))),
        printed=sp.Eq(u, sp.Piecewise((1, x > l), (profile, True))),
        verdict="agrees",
        parameters=(P_x, P_l),
        constraints=(Constraint(l <= 1, "the Phase 1 profile holds only for l <= 1"),),
        checks=(
            _check(
                "numeric BVP u'' = 2, u'(0) = 0, u(l) = 1 (Chebyshev collocation)",
                _run_unit_profile1,
                {"l": (0.05, 1.0)},
            ),
        ),
    )


def _run_wall1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    rng = np.random.default_rng(int(1e6 * p["seed"]))
    tumour, healthy = _cells(rng, p["L"], p["mu_t"], 5), _cells(rng, p["L_h"], p["mu_h"], 4)
    wall = p["d_over_length"] * (p["L"] + p["L_h"])
    stretch = _bar_equilibrium(tumour + healthy, wall)
    # the record's d from the layers' stretches (the first cell of each), against the wall
    closed = d.twin(L=p["L"], L_h=p["L_h"], alpha_t=float(stretch[0]), alpha_h=float(stretch[5]))
    return closed, wall


_LAYER_SPACE = {"L_h": (0.1, 5.0), "mu_h": (0.3, 3.0), "d_over_length": (0.4, 1.3), "seed": (0.0, 1.0)}


@chapter.register("1.26")
def wall_constraint_phase1() -> Derivation:
    """Phase 1 wall constraint d = L α_t(n) + L_h α_h(n), an implicit equation for n (1.26)."""
    return Derivation(
        title="Layered tumour, Phase 1: the wall constraint",
        section="1.2.5",
        assumptions=(
            "The stress is uniform, so each layer has a uniform stretch α_t(n) or α_h(n).",
            "The tumour's grown reference length is L, the healthy layer's L_h (= d − L0 when the "
            "tumour starts stress-free at L0).",
        ),
        steps=_length_steps(1, (("t", alpha_t, L), ("h", alpha_h, L_h))),
        result=sp.Eq(d_wall, L * alpha_t + L_h * alpha_h),
        printed=sp.Eq(d_wall, L * alpha_t + L_h * alpha_h),
        verdict="agrees",
        note="The printed middle step integrates the healthy layer over [0, d − L0]: its reference "
        "length when the tumour starts stress-free at L0, named L_h in the last step.",
        parameters=(P_L, P_Lh, P_at, P_ah),
        checks=(
            _check(
                "equilibrium of a composite bar between walls (Newton on the nodes of random cells, the "
                "energy of the Fig 1.5 law): the wall position against the record with the cells' stretches",
                _run_wall1,
                {**_LAYER_SPACE, "L": (0.1, 5.0), "mu_t": (0.3, 3.0)},
                tolerance=1e-12,
            ),
        ),
    )


_GROWTH1 = _STOP * alpha_t * L * (1 - sp.Rational(2, 3) * alpha_t**2 * L**2)


def _run_growth1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stresses = np.linspace(-1.5, p["n_max"], 7)
    front = p["front"]
    intake = _unit_state(front, phase=1).intake
    reference = np.where(stresses > -1, (1 + stresses) * intake, 0.0)
    lengths = front / p["alpha_t"]
    return d.twin(n=stresses, alpha_t=p["alpha_t"], L=lengths), reference


@chapter.register("1.27")
def phase1_tumour_growth() -> Derivation:
    """Phase 1 growth ∂t L = H(1 + n)(1 + n) α_t L (1 − (2/3) α_t² L²) (1.27)."""
    front = alpha_t * L
    return Derivation(
        title="Layered tumour, Phase 1: growth of the tumour",
        section="1.2.5",
        assumptions=("(1.24) integrated over the tumour's material; the profile (1.25) with l = α_t L.",),
        steps=(
            *_intake_steps(),
            Step(sp.Eq(l, front), "the front is the tumour's current length α_t L (1.26)", premise=True),
            Step(
                sp.Eq(sp.Derivative(_L_of(t), t), _GROWTH1),
                "the profile (1.25) integrated up to the front l = α_t L",
                using=(
                    (sp.Derivative(_L_of(t), t), _STOP * sp.Integral(u_of(x), (x, 0, l))),
                    (u_of(x), sp.Piecewise((1, x > l), (x**2 + 1 - l**2, True))),
                    (l, front),
                ),
                by=(4, "1.25", 5),
                op="integrate",
            ),
        ),
        result=sp.Eq(sp.Derivative(_L_of(t), t), _GROWTH1),
        printed=sp.Eq(sp.Derivative(_L_of(t), t), _GROWTH1),
        verdict="agrees",
        parameters=(P_n, P_at, P_L),
        constraints=(
            Constraint(alpha_t * L <= 1 + _SLACK, "Phase 1 holds only while the front alpha_t L <= 1"),
        ),
        checks=(
            _check(
                "(1 + n) ∫_0^l u with u from the numeric BVP u'' = 2 (Chebyshev collocation)",
                _run_growth1,
                {"front": (0.05, 1.0), "alpha_t": (0.2, 2.0), "n_max": (0.0, 2.0)},
            ),
        ),
    )


def _run_unit_profile2(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    where = np.linspace(0.0, 1.3 * p["l"], 14)
    state = _unit_state(p["l"], phase=2)
    return d.twin(x=where, l=p["l"]), np.where(where > p["l"], 1.0, state(np.minimum(where, p["l"])))


@chapter.register("1.28")
def dimensionless_profile2() -> Derivation:
    """Dimensionless Phase 2 profile u = (x + 1 − l)² on [l − 1, l], 0 below (1.28)."""
    profile = (x + 1 - l) ** 2
    return Derivation(
        title="Layered tumour, Phase 2: the dimensionless nutrient profile",
        section="1.2.5",
        assumptions=("(1.12) in the variables (1.23).",),
        steps=(
            Step(
                sp.Eq(_U_DIM, _PROFILE2_DIM),
                "(1.12) in the dimensional variables: the nutrient U at the position x̂, the front l̂",
                premise=True,
            ),
            Step(sp.Eq(_X_DIM, a * x), "positions in units of the permeation length a (1.23)", premise=True),
            Step(sp.Eq(_FRONT_DIM, a * l), "and so the front, l̂ = a l", premise=True),
            Step(sp.Eq(_U_DIM, u0 * u), "the nutrient in units of u0 (1.23)", premise=True),
            Step(
                sp.Eq(u, sp.Piecewise((1, x > l), (profile, x >= l - 1), (0, True))),
                "the bath, the living rim [l − 1, l] and the necrotic core",
                using=(
                    (u, _U_DIM / u0),
                    (_U_DIM, _PROFILE2_DIM),
                    (_X_DIM, a * x),
                    (_FRONT_DIM, a * l),
                ),
                by=(4, 1, 2, 3),
            ),
        ),
        result=sp.Eq(u, sp.Piecewise((1, x > l), (profile, x >= l - 1), (0, True))),
        printed=sp.Eq(u, sp.Piecewise((1, x > l), (profile, x >= l - 1), (0, True))),
        verdict="agrees",
        parameters=(P_x, P_l),
        constraints=(Constraint(l >= 1, "the Phase 2 profile holds only for l >= 1"),),
        checks=(
            _check(
                "numeric free-boundary BVP u'' = 2, u = u' = 0 at the necrotic boundary, u(l) = 1",
                _run_unit_profile2,
                {"l": (1.05, 6.0)},
            ),
        ),
    )


_GROWTH2 = _STOP / 3


def _run_growth2(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stresses = np.linspace(-1.5, p["n_max"], 7)
    intake = _unit_state(p["front"], phase=2).intake
    return d.twin(n=stresses), np.where(stresses > -1, (1 + stresses) * intake, 0.0)


@chapter.register("1.29")
def phase2_tumour_growth() -> Derivation:
    """Phase 2 growth ∂t(L_n + L_t) = H(1 + n)(1 + n)/3 (1.29)."""
    core = alpha_n * L_n
    total = sp.Derivative(_L_of(t), t)
    return Derivation(
        title="Layered tumour, Phase 2: growth of necrotic plus tumorous tissue",
        section="1.2.5",
        assumptions=("As (1.27), with the Phase 2 profile (1.28); the core ends at α_n L_n = l − 1.",),
        steps=(
            *_intake_steps(),
            Step(
                sp.Eq(l, core + alpha_t * L_t),
                "the front: the current lengths of the necrotic core and of the tumorous rim",
                premise=True,
            ),
            Step(
                sp.Eq(l, core + 1),
                "the rim has current length 1 (1.31)",
                using=((L_t, 1 / alpha_t),),
                by=(5, "1.31"),
            ),
            Step(
                sp.Eq(total, _GROWTH2),
                "the profile (1.28) up to the front l = α_n L_n + 1: only the rim [α_n L_n, α_n L_n + 1] "
                "takes up nutrient",
                using=(
                    (total, _STOP * sp.Integral(u_of(x), (x, 0, l))),
                    (u_of(x), sp.Piecewise((1, x > l), ((x + 1 - l) ** 2, x >= l - 1), (0, True))),
                    (l, core + 1),
                ),
                spot={n: (-1.25, -0.75)},  # around the stop n = −1, where H(1 + n) switches
                by=(4, "1.28", 6),
                op="integrate",
            ),
        ),
        result=sp.Eq(total, _GROWTH2),
        printed=sp.Eq(total, _GROWTH2),
        verdict="agrees",
        note="L here is the total grown length L_n + L_t of necrotic and tumorous tissue. The chapter "
        "writes ∂t(L_n + L), its L being the tumorous length, named L_t in (1.31): notation, not "
        "mathematics.",
        parameters=(P_n,),
        checks=(
            _check(
                "(1 + n) ∫_0^l u with u from the numeric free-boundary BVP u'' = 2",
                _run_growth2,
                {"front": (1.05, 6.0), "n_max": (0.0, 2.0)},
            ),
        ),
    )


def _run_wall2(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    from scipy.optimize import brentq

    rim = p["front"] - _unit_state(p["front"], phase=2).necrotic  # the living rim's width (BVP)
    seed = int(1e6 * p["seed"])
    wall = rim + p["d_over_length"] * (p["L_n"] + p["L_h"])  # room for the rim, the rest pressed or pulled

    def bar(grown_rim: float) -> tuple[list[tuple[float, float]], np.ndarray]:
        rng = np.random.default_rng(seed)
        cells = (
            _cells(rng, p["L_n"], p["mu_n"], 3)
            + _cells(rng, grown_rim, p["mu_t"], 3)
            + _cells(rng, p["L_h"], p["mu_h"], 3)
        )
        return cells, _bar_equilibrium(cells, wall)

    def rim_mismatch(grown_rim: float) -> float:
        cells, stretch = bar(grown_rim)
        return sum(c[0] * x_ for c, x_ in zip(cells[3:6], stretch[3:6], strict=True)) - rim

    # the rim's grown length at which its current length is the living rim of the nutrient BVP
    grown_rim = brentq(rim_mismatch, 1e-6 * rim, 1e3 * rim, xtol=1e-15, rtol=8.9e-16)
    _, stretch = bar(grown_rim)
    scale = rim  # the unit of length of (1.23) is the permeation length: the rim's width
    closed = d.twin(
        L_n=p["L_n"] / scale, alpha_n=float(stretch[0]), alpha_h=float(stretch[6]), L_h=p["L_h"] / scale
    )
    return closed, wall / scale


@chapter.register("1.30")
def wall_constraint_phase2() -> Derivation:
    """Phase 2 wall constraint d = L_n α_n + 1 + α_h L_h (1.30)."""
    return Derivation(
        title="Layered tumour, Phase 2: the wall constraint",
        section="1.2.5",
        assumptions=("Three layers: necrotic L_n, tumorous L_t, healthy L_h; α_t L_t = 1 (1.31).",),
        steps=(
            *_length_steps(1, (("n", alpha_n, L_n), ("t", alpha_t, L_t), ("h", alpha_h, L_h))),
            Step(
                sp.Eq(d_wall, L_n * alpha_n + 1 + alpha_h * L_h),
                "the tumorous rim has current length α_t L_t = 1 (1.31)",
                using=((d_wall, L_n * alpha_n + L_t * alpha_t + L_h * alpha_h), (L_t, 1 / alpha_t)),
                by=(5, "1.31"),
            ),
        ),
        result=sp.Eq(d_wall, L_n * alpha_n + 1 + alpha_h * L_h),
        printed=sp.Eq(d_wall, L_n * alpha_n + 1 + alpha_h * L_h),
        verdict="agrees",
        parameters=(P_Ln, P_an, P_ah, P_Lh),
        checks=(
            _check(
                "equilibrium of a three-layer bar between walls (Newton on random cells, the Fig 1.5 law), "
                "the rim's grown length set by brentq so that its current width is the living rim of the "
                "numeric free-boundary BVP",
                _run_wall2,
                {
                    **_LAYER_SPACE,
                    "front": (1.05, 6.0),
                    "L_n": (0.1, 3.0),
                    "mu_n": (0.3, 3.0),
                    "mu_t": (0.3, 3.0),
                },
                tolerance=1e-10,
            ),
        ),
    )


def _run_rim(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    fronts = np.linspace(1.05, p["front"], 4)
    widths = [x_ - _unit_state(x_, phase=2).necrotic for x_ in fronts]
    return np.full(fronts.size, d.twin()), widths


@chapter.register("1.31")
def rim_current_length() -> Derivation:
    """The tumorous tissue spans a current length α_t L_t = 1, the permeation length (1.31)."""
    return Derivation(
        title="Layered tumour, Phase 2: the tumorous rim has current length 1",
        section="1.2.5",
        assumptions=("Tissue is tumorous where it receives nutrient, necrotic where u = 0 (1.28).",),
        steps=(
            Step(
                sp.Eq(u, (x + 1 - l) ** 2),
                "(1.28) on the living rim l − 1 <= x <= l",
                using=((u, sp.Piecewise((1, x > l), ((x + 1 - l) ** 2, x >= l - 1), (0, True))),),
                spot={x: (2.5, 3.0), l: (3.0, 3.5)},
                by=("1.28",),
            ),
            Step(sp.Eq(u, 0), "no nutrient reaches the necrotic core: u = 0 at its boundary x", premise=True),
            Step(
                sp.Eq(x, l - 1),
                "so the necrotic core ends at x = l − 1",
                solves=sp.Eq((x + 1 - l) ** 2, 0),
                using=((u, sp.S.Zero),),
                by=(1, 2),
            ),
            Step(
                sp.Eq(alpha_t * L_t, l - x),
                "the tumorous tissue fills the rim from the core's boundary x to the front l: its current "
                "length is α_t L_t",
                premise=True,
            ),
            Step(
                sp.Eq(alpha_t * L_t, 1),
                "so the tumorous rim spans one permeation length",
                using=((alpha_t * L_t, l - x), (x, l - 1)),
                by=(4, 3),
            ),
        ),
        result=sp.Eq(alpha_t * L_t, 1),
        printed=sp.Eq(alpha_t * L_t, 1),
        verdict="agrees",
        parameters=(),
        checks=(
            _check(
                "the rim width l − ρ from the numeric free-boundary BVP u'' = 2 (brentq on the flux)",
                _run_rim,
                {"front": (1.1, 8.0)},
            ),
        ),
    )


def _run_asymptote(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    from .._numeric import invert_increasing

    sample = {**_DIMENSIONAL, **p, "d": p["L0"] + p["Lh"]}  # a stress-free start
    _, fronts = _dimensional_model(sample, np.array([0.0, p["T"]]))
    healthy = invert_increasing(lambda x_: sample["mu_h"] / 3 * (x_**2 - 1 / x_), -1.0)  # α_h at σ = σ*
    return d.twin(d=sample["d"], L_h=p["Lh"], alpha_h_star=healthy), fronts[-1]


#: the dimensional constants of the independent model (κ, u0, a, |σ*|) and the Fig 1.5 moduli µ_i/|σ*|


@chapter.register("1.32")
def layered_asymptote() -> Derivation:
    """Asymptote of the front, l → d − α_h(σ*) L_h as t → ∞ (1.32)."""
    return Derivation(
        title="Layered tumour: the asymptotic size",
        section="1.2.5",
        assumptions=(
            "(1.29)–(1.31); growth stops only where 1 + n = 0, so the stress tends to σ* (n → −1).",
        ),
        steps=(
            Step(
                sp.Eq(l, alpha_n * L_n + alpha_t * L_t),
                "the front: the current lengths of the necrotic core and of the tumorous rim",
                premise=True,
            ),
            Step(
                sp.Eq(l, alpha_n * L_n + 1),
                "the rim has current length 1 (1.31)",
                using=((L_t, 1 / alpha_t),),
                by=(1, "1.31"),
            ),
            Step(
                sp.Eq(l, d_wall - alpha_h * L_h),
                "(1.30) solved for the front, at every time",
                using=((l, alpha_n * L_n + 1), (d_wall, L_n * alpha_n + 1 + alpha_h * L_h)),
                by=(2, "1.30"),
            ),
            Step(
                sp.Eq(alpha_h, alpha_h_star),
                "growth (1.29) stops only at n = −1: for large times the stress tends to σ* and the healthy "
                "stretch to α_h(σ*)",
                premise=True,
            ),
            Step(
                sp.Eq(sp.Limit(l_of(t), t, sp.oo), d_wall - alpha_h_star * L_h),
                "so as t → ∞ the front l = d − α_h L_h tends to",
                using=((l_of(t), d_wall - alpha_h * L_h), (alpha_h, alpha_h_star)),
                by=(3, 4),
                op="limit",
            ),
        ),
        result=sp.Eq(sp.Limit(l_of(t), t, sp.oo), d_wall - alpha_h_star * L_h),
        printed=sp.Eq(sp.Limit(l_of(t), t, sp.oo), d_wall - alpha_h_star * L_h),
        verdict="agrees",
        note="Fig 1.5 (µ_i = −σ*): α_h(σ*) is the root of α³ + 3α − 1 = 0, about 0.3222. The approach "
        "to the asymptote is exponential, not reached in finite time. The size is set by d, the "
        "healthy tissue's law and σ*, as the chapter concludes.",
        parameters=(P_d, P_Lh, P_ahs),
        checks=(
            _check(
                "the dimensional model from (1.22), the wall constraint (brentq on σ with the "
                "dimensional neo-Hookean laws) and the numeric nutrient BVP, integrated to t = T",
                _run_asymptote,
                {
                    "L0": (0.2, 0.9),
                    "Lh": (1.5, 3.0),
                    "mu_n": (0.5, 2.0),
                    "mu_t": (0.5, 2.0),
                    "mu_h": (0.5, 2.0),
                    "T": (1500.0, 2000.0),
                },
                extra=({"L0": 0.5, "Lh": 2.5, "mu_n": 1.0, "mu_t": 1.0, "mu_h": 1.0, "T": 1500.0},),
                draws=2,
            ),
        ),
    )
