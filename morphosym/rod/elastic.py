"""§1.2 and §1.2.1: the geometric stretch and the pure elastic rod, Hookean and neo-Hookean."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from .._checks import Check
from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._numeric import ArrayLike, Constraint
from .._numeric import invert_increasing as _invert_law
from .._numeric import solve_ivp_strict as _solve_ivp
from ..symbols import (
    L0,
    S0,
    UNICODE_NAMES,
    E,
    alpha,
    l,
    lambda_,
    mu,
    s,
    s_of,
    sigma,
)
from ..symbols import q_ratio as _q
from ._common import (
    HOOKE,
    NEO_HOOKEAN,
    P_E,
    P_L0,
    P_S0,
    P_mu,
    P_sigma,
    _hooke,
    _neo_hookean,
    _neo_hookean_root_mp,
)

# ===================================================================== §1.2 geometric stretch


@chapter.register("1.1")
def geometric_stretch() -> Derivation:
    """Geometric stretch λ = ∂s/∂S0 of the rod (1.1)."""
    relation = sp.Eq(lambda_, sp.Derivative(s_of(S0), S0))
    return Derivation(
        title="Geometric stretch",
        section="1.2",
        assumptions=(
            "A rod of initial length L0; S0 is the position along it in the initial configuration "
            "and s the position in the current configuration.",
        ),
        steps=(Step(relation, "definition of the geometric stretch", premise=True),),
        result=relation,
        printed=relation,
        verdict="definition",
        note="λ > 1 is elongation, λ < 1 a reduction; λ is constant for a uniform stretch.",
    )


# ===================================================================== §1.2.1 pure elastic


def _hooke_rod_numeric(E_: float, stress: float, positions: np.ndarray) -> np.ndarray:
    """s(S0): ds/dS0 = α with α from Hooke's law inverted by brentq, s(0) = 0, by SciPy ODE integration."""
    stretch = _invert_law(lambda x: float(_hooke(x, E_)), stress)
    positions = np.asarray(positions, dtype=float)
    solution = _solve_ivp(lambda _, y: [stretch], (0.0, positions[-1]), [0.0], t_eval=positions)
    return solution.y[0]


_HOOKE_SPACE = {"E": (0.1, 100.0), "sigma_over_E": (-0.95, 10.0), "L0": (0.1, 10.0)}


def _run_hooke_position(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stress = p["sigma_over_E"] * p["E"]
    positions = np.linspace(0.0, p["L0"], 9)[1:]
    closed = d.twin(sigma=stress, E=p["E"], S0=positions)
    return closed, _hooke_rod_numeric(p["E"], stress, positions)


@chapter.register("1.2")
def hooke_rod_position() -> Derivation:
    """Position s(S0) = (σ/E + 1) S0 in a Hookean rod under uniform stress (1.2)."""
    solved = sp.Eq(alpha, sigma / E + 1)
    return Derivation(
        title="Hookean rod: position under uniform stress",
        section="1.2.1",
        assumptions=(
            "Pure elastic deformation: the geometric stretch is the elastic stretch, λ = α.",
            "Hooke's law σ = E(α − 1) with Young's modulus E > 0; the stress σ is uniform.",
            "The end S0 = 0 stays at s = 0.",
        ),
        steps=(
            Step(sp.Eq(sigma, HOOKE), "Hooke's law for a linear material", premise=True),
            Step(solved, "solve Hooke's law for α", solves=sp.Eq(sigma, HOOKE), by=(1,)),
            Step(sp.Eq(lambda_, alpha), "pure elastic deformation: λ = α", premise=True),
            Step(
                sp.Eq(sp.Derivative(s_of(S0), S0), solved.rhs),
                "insert α in (1.1): ∂s/∂S0 = λ = α",
                using=((sp.Derivative(s_of(S0), S0), lambda_), (lambda_, alpha), (alpha, solved.rhs)),
                by=("1.1", 3, 2),
            ),
            Step(sp.Eq(s_of(0), 0, evaluate=False), "the end S0 = 0 stays at s = 0", premise=True),
            Step(
                sp.Eq(s_of(S0), (sigma / E + 1) * S0),
                "integrate the uniform stretch from s(0) = 0",
                ode=(sp.Eq(sp.Derivative(s_of(S0), S0), solved.rhs), {s_of(0): 0}),
                using=((s_of(0), sp.Integer(0)),),
                by=(4, 5),
            ),
        ),
        result=sp.Eq(s, (sigma / E + 1) * S0),
        printed=sp.Eq(s, (sigma / E + 1) * S0),
        verdict="agrees",
        note="The text extraction drops the parentheses of (σ/E + 1); the printed form is "
        "otherwise as derived.",
        parameters=(P_sigma, P_E, P_S0),
        constraints=(Constraint(sigma > -E, "sigma must exceed -E (the stretch 1 + sigma/E > 0)"),),
        checks=(
            _check(
                "SciPy ODE integration of ds/dS0 = α, α from Hooke's law by brentq",
                _run_hooke_position,
                _HOOKE_SPACE,
            ),
        ),
    )


def _run_hooke_length(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stresses = p["E"] * np.linspace(-0.9, p["sigma_over_E"] + 1.0, 7)
    reference = np.array([_hooke_rod_numeric(p["E"], x, np.array([p["L0"]]))[-1] for x in stresses])
    return d.twin(sigma=stresses, E=p["E"], L0=p["L0"]), reference


@chapter.register("1.2a")
def hooke_rod_length() -> Derivation:
    """Length l = (σ/E + 1) L0 of a Hookean rod: linear in the stress (1.2a)."""
    length = (sigma / E + 1) * L0
    return Derivation(
        title="Hookean rod: length linear in the stress",
        section="1.2.1",
        assumptions=("As for (1.2).",),
        steps=(
            Step(sp.Eq(l, s_of(L0)), "the length is the position of the end S0 = L0", premise=True),
            Step(sp.Eq(s_of(L0), sp.Subs(s_of(S0), S0, L0)), "the position s(S0) at S0 = L0", op="identity"),
            Step(
                sp.Eq(l, length),
                "the position (1.2) at the end: linear in the stress",
                using=(
                    (l, s_of(L0)),
                    (s_of(L0), sp.Subs(s_of(S0), S0, L0)),
                    (s_of(S0), (sigma / E + 1) * S0),
                ),
                by=(1, 2, "1.2"),
            ),
        ),
        result=sp.Eq(l, length),
        printed=sp.Eq(l, (sigma / E + 1) * L0),
        verdict="agrees",
        parameters=(P_sigma, P_E, P_L0),
        constraints=(Constraint(sigma > -E, "sigma must exceed -E (the stretch 1 + sigma/E > 0)"),),
        checks=(
            _check(
                "SciPy ODE integration of ds/dS0 = α to S0 = L0 over a range of stresses",
                _run_hooke_length,
                _HOOKE_SPACE,
            ),
        ),
    )


# ----------------------------------------------------------- the real positive root of a cubic
_SPLIT = 3 * sp.Integer(2) ** sp.Rational(-2, 3)  # 3/∛4: the cubic's discriminant vanishes


def _root_branches(q: sp.Basic) -> tuple[sp.Basic, sp.Basic, sp.Basic]:
    """The three cancellation-free forms of the positive root of x³ − q x − 1 = 0."""
    cardano_u = (sp.Rational(1, 2) + sp.sqrt(sp.Rational(1, 4) - q**3 / 27)) ** sp.Rational(1, 3)
    hyperbolic = 2 * sp.sqrt(-q / 3) * sp.sinh(sp.asinh(3 * sp.sqrt(3) / (2 * (-q) ** sp.Rational(3, 2))) / 3)
    cardano = cardano_u + q / (3 * cardano_u)
    trigonometric = 2 * sp.sqrt(q / 3) * sp.cos(sp.acos(3 * sp.sqrt(3) / (2 * q ** sp.Rational(3, 2))) / 3)
    return hyperbolic, cardano, trigonometric


def _positive_root(q: sp.Basic) -> sp.Piecewise:
    hyperbolic, cardano, trigonometric = _root_branches(q)
    # Branch points chosen for conditioning: the hyperbolic form is exact for every q < 0 but is
    # 0·∞ as q → 0⁻; Cardano's is well conditioned on [−1, 3/∛4] (its two terms at worst cancel by
    # a factor 1.5, at q = −1); the trigonometric form takes the three-real-root regime.
    return sp.Piecewise((hyperbolic, q < -1), (cardano, q <= _SPLIT), (trigonometric, True))


def _root_range(stress: sp.Symbol) -> Constraint:
    # beyond this the hyperbolic branch's (−q)^(3/2) overflows in double precision
    name = stress.name
    return Constraint(
        sp.Abs(stress / mu) <= sp.Float(1e200),
        f"|{name}/mu| must be at most 1e200 (the closed form overflows in double precision beyond)",
    )


def _law_cubic(unknown: sp.Symbol, stress: sp.Symbol, law_reason: str) -> tuple[Step, ...]:
    """From the law σ = µ(x² − 1/x) (a premise) to the cubic µx³ − σx − µ = 0: the start of
    :func:`_root_steps`."""
    law = NEO_HOOKEAN.subs(alpha, unknown)
    return (
        Step(sp.Eq(stress, law), law_reason, premise=True),
        Step(
            sp.Eq(mu * unknown**3 - stress * unknown - mu, 0),
            f"multiply by {UNICODE_NAMES[unknown]} > 0: a cubic in the stretch",
            using=((stress, law),),
            by=(1,),
        ),
    )


def _root_steps(unknown: sp.Symbol, stress: sp.Symbol, origin: tuple[Step, ...]) -> tuple[Step, ...]:
    """Steps from the cubic µx³ − σx − µ = 0, the last of ``origin``, to the closed-form positive
    root x(σ/µ)."""
    law = NEO_HOOKEAN.subs(alpha, unknown)
    cubic = sp.Eq(mu * unknown**3 - stress * unknown - mu, 0)
    if origin[-1].relation != cubic:
        raise ValueError(f"the steps before the root end with {origin[-1].relation}, not the cubic {cubic}")
    x, q = UNICODE_NAMES[unknown], f"q = {UNICODE_NAMES[stress]}/µ"
    hyperbolic, cardano, trigonometric = _root_branches(_q)
    ratio = ((stress, _q * mu),)
    n = len(origin)  # the cubic's step number
    scale = n + 4  # the step that defines q
    return (
        *origin,
        Step(
            sp.Gt(sp.diff(law, unknown), 0, evaluate=False),
            f"the law increases strictly in {x} > 0 …",
            op="identity",
        ),
        Step(
            sp.Eq(sp.Limit(law, unknown, 0, "+"), -sp.oo),
            f"… from −∞ at {x} → 0",
            op="identity",
        ),
        Step(
            sp.Eq(sp.Limit(law, unknown, sp.oo), sp.oo),
            f"… to ∞: exactly one positive root {x} for every {q}",
            op="identity",
        ),
        Step(sp.Eq(_q, stress / mu), f"{q}: the stress in units of the modulus", premise=True),
        Step(
            sp.Eq(unknown, hyperbolic),
            f"{q} < −1: hyperbolic form of the single real root (no cancellation at large |q|)",
            solves=cubic,
            using=ratio,
            spot={_q: (-40.0, -1.0), mu: (0.2, 5.0)},
            by=(n, scale),
        ),
        Step(
            sp.Eq(unknown, cardano),
            f"−1 ≤ {q} ≤ 3/∛4: Cardano's formula, one real root (the terms cancel by at most 1.5×)",
            solves=cubic,
            using=ratio,
            spot={_q: (-1.0, float(_SPLIT)), mu: (0.2, 5.0)},
            by=(n, scale),
        ),
        Step(
            sp.Eq(unknown, trigonometric),
            f"{q} > 3/∛4: three real roots; the largest (trigonometric form) is the positive one",
            solves=cubic,
            using=ratio,
            spot={_q: (float(_SPLIT), 40.0), mu: (0.2, 5.0)},
            by=(n, scale),
        ),
        Step(
            sp.Eq(sp.Subs(cardano, _q, _SPLIT), sp.Subs(trigonometric, _q, _SPLIT)),
            f"the Cardano and trigonometric forms meet at {q} = 3/∛4 (both 2^(2/3))",
            op="identity",
        ),
        Step(
            sp.Eq(unknown, _positive_root(stress / mu)),
            f"assemble the three branches: the positive root over the whole range of {q}",
            solves=cubic,
            using=ratio,
            # q over all three branches, each a good share of the draws (the middle one is narrow)
            spot={_q: (-3.0, 4.0), mu: (0.2, 5.0)},
            # the cubic, q, its three branches; the monotonicity and limits (one positive root) and
            # the branches' meeting at 3/∛4 back the choice of the root and of the splits
            by=(n, n + 1, n + 2, n + 3, scale, scale + 1, scale + 2, scale + 3, scale + 4),
        ),
    )


_STRETCH_SPACE = {"sigma_over_mu": (-40.0, 40.0), "mu": (0.2, 5.0)}
_STRETCH_EDGES = (
    {"sigma_over_mu": 0.0, "mu": 1.0},
    {"sigma_over_mu": float(_SPLIT), "mu": 2.0},
    {"sigma_over_mu": -1e-3, "mu": 1.0},
)


def _run_stretch_brentq(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stresses = p["mu"] * np.array([p["sigma_over_mu"], 0.5 * p["sigma_over_mu"], -p["sigma_over_mu"]])
    closed = d.twin(sigma=stresses, mu=p["mu"])
    reference = [_invert_law(lambda x: float(_neo_hookean(x, p["mu"])), x) for x in stresses]
    return closed, np.array(reference)


def _run_stretch_mpmath(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    modulus = mpmath.mpf(p["mu"])
    closed, reference = [], []
    for q in (p["sigma_over_mu"], 0.5 * p["sigma_over_mu"], -p["sigma_over_mu"]):
        stress = mpmath.mpf(q) * modulus
        reference.append(_neo_hookean_root_mp(stress, modulus))
        closed.append(d.twin.mp(sigma=stress, mu=modulus))
    return closed, reference


def _stretch_checks() -> tuple[Check, ...]:
    return (
        _check(
            "scipy brentq on the neo-Hookean law σ = µ(α² − 1/α)",
            _run_stretch_brentq,
            _STRETCH_SPACE,
            tolerance=1e-12,
            extra=_STRETCH_EDGES,
        ),
        _check(
            "mpmath findroot on the neo-Hookean law at 30 digits",
            _run_stretch_mpmath,
            _STRETCH_SPACE,
            tolerance=1e-25,
            precision="mpmath",
            extra=_STRETCH_EDGES,
        ),
    )


@chapter.register("1.2b")
def neo_hookean_rod_stretch() -> Derivation:
    """Stretch α(σ) of the neo-Hookean rod σ = µ(α² − α⁻¹): the real positive root (1.2b)."""
    return Derivation(
        title="Neo-Hookean rod: stretch as a function of the stress",
        section="1.2.1",
        assumptions=(
            "Pure elastic deformation λ = α; the neo-Hookean law σ = µ(α² − 1/α), µ > 0.",
            "The stretch is positive: the inverse α(σ) is the real positive root.",
        ),
        steps=_root_steps(alpha, sigma, _law_cubic(alpha, sigma, "the neo-Hookean law (§1.2.1)")),
        result=sp.Eq(alpha, _positive_root(sigma / mu)),
        printed=sp.Eq(sigma, NEO_HOOKEAN),
        verdict="agrees",
        note="The chapter prints the law; the inverse, and the rod length l = α(σ) L0, are "
        "derived here. The extraction drops the law's parentheses: σ = µ α2 − α−1.",
        parameters=(P_sigma, P_mu),
        constraints=(_root_range(sigma),),
        checks=_stretch_checks(),
    )


def neo_hookean_stretch(sigma: ArrayLike, mu: ArrayLike) -> Any:
    """Stretch α(σ) of the neo-Hookean rod σ = µ(α² − α⁻¹), the real positive root (1.2b).

    Parameters
    ----------
    sigma : float or array
        Stress, any real value.
    mu : float or array
        Modulus µ > 0.

    Returns
    -------
    float or ndarray
        α > 0 with µ(α² − 1/α) = σ.
    """
    return chapter["1.2b"].twin(sigma=sigma, mu=mu)
