"""§1.2.3, the 1D tumour: the nutrient profiles of both phases, the front laws, t_cr (1.6)-(1.14c).

The records' numeric checks and the public functions (:func:`front_1d`, :func:`crossover_time`,
:func:`timescale_study`) live in :mod:`morphosym.tumour._one_d_numeric`; the functions are importable
from here."""

from __future__ import annotations

import sympy as sp

from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._derivation import unevaluated_eq as _eq
from .._numeric import Constraint
from ..symbols import (
    S0,
    D,
    Q,
    S,
    S_of,
    a,
    alpha,
    gamma,
    gamma_dot,
    gamma_of,
    kappa,
    l,
    l0,
    l_dot,
    l_of,
    lambda_,
    rho,
    s,
    s_of,
    t,
    t_cr,
    u,
    u0,
    u_of,
    x,
)
from ..symbols import X_pos as _X
from ..symbols import constant_A as _A1
from ..symbols import constant_B as _B1
from ..symbols import l_1 as _L1
from ..symbols import l_2 as _L2
from ._common import (
    _SLACK,
    P_D,
    P_Q,
    P_S,
    P_a,
    P_alpha,
    P_gamma,
    P_kappa,
    P_l,
    P_l0,
    P_s,
    P_t,
    P_t_cr,
    P_u,
    P_u0,
    P_x,
    _core_boundary,
    _core_constants,
    _exponential_while_small,
    _quasi_static,
)
from ._one_d_numeric import (
    _FRONT_SPACE,
    _LINE_SPACE,
    _START_SPACE,
    _run_crossover,
    _run_exponential,
    _run_front1,
    _run_front2,
    _run_front_both,
    _run_local_law,
    _run_permeation,
    _run_phase1_profile,
    _run_phase2_profile,
    _run_profiles_meet,
    _run_solution1,
    _run_solution2,
    _run_speed_at_crossover,
    _run_velocity1,
)

# the public functions and the front simulation (read by faces.figures), importable from here
from ._one_d_numeric import _front_simulation as _front_simulation
from ._one_d_numeric import crossover_time as crossover_time
from ._one_d_numeric import front_1d as front_1d
from ._one_d_numeric import timescale_study as timescale_study

# ===================================================================== §1.2.3 the 1D tumour


@chapter.register("1.6")
def nutrient_growth_law() -> Derivation:
    """Growth in proportion to the nutrient intake, ∂t S = κ ∫_0^s u dx (1.6)."""
    relation = sp.Eq(sp.Derivative(S_of(S0, t), t), kappa * sp.Integral(u_of(x, t), (x, 0, s_of(S0, t))))
    return Derivation(
        title="Tumour growth driven by the nutrient intake",
        section="1.2.3",
        assumptions=(
            "A line of tumour: centre at S0 = 0, tip at S0 = L0, in a bath of nutrient at concentration u0.",
            "S(S0, t) is the grown (stress-free) reference length of the material in [0, S0], s(S0, t) "
            "its current length; u(x, t) is the line concentration of nutrient.",
            "No compression by the surrounding tissue (α = 1 in this section).",
        ),
        steps=(
            Step(relation, "any region [0, S0] grows in proportion to its nutrient intake", premise=True),
        ),
        result=relation,
        printed=relation,
        verdict="definition",
        note="The left-hand side is the rate of the grown reference length S (not of the current "
        "length s): differentiating in S0 gives (1.7) with its factor α.",
    )


@chapter.register("1.7")
def local_growth_law() -> Derivation:
    """Local growth law ∂t γ = κ α γ u, from (1.6) differentiated in S0 (1.7)."""
    position = s_of(S0, t)
    intake = kappa * sp.Integral(u_of(x, t), (x, 0, position))
    leibniz = kappa * u_of(position, t) * sp.Derivative(position, S0)
    return Derivation(
        title="Local growth law of the tumour",
        section="1.2.3",
        assumptions=(
            "(1.6), with S(S0, t) = ∫_0^S0 γ dS0 the grown reference length.",
            "The geometric stretch is λ = ∂s/∂S0 = α γ (1.17).",
        ),
        steps=(
            Step(
                _eq(S_of(S0, t), sp.Integral(gamma_of(_X, t), (_X, 0, S0))),
                "the grown reference length is the integral of the growth stretch",
                premise=True,
            ),
            Step(
                _eq(lambda_, sp.Derivative(position, S0)),
                "the geometric stretch λ = ∂s/∂S0 of the current length",
                premise=True,
            ),
            Step(
                _eq(sp.Derivative(position, S0), alpha * gamma_of(S0, t)),
                "λ = α γ (1.17)",
                using=(
                    (sp.Derivative(position, S0), lambda_),
                    (lambda_, alpha * gamma),
                    (gamma, gamma_of(S0, t)),
                ),
                by=(2, "1.17"),
            ),
            Step(
                _eq(sp.Derivative(S_of(S0, t), t, S0), sp.Derivative(gamma_of(S0, t), t)),
                "∂S0 of the left-hand side of (1.6): ∂S/∂S0 = γ, so it is the rate of γ",
                by=(1,),
                op="differentiate",
            ),
            Step(
                _eq(sp.Derivative(S_of(S0, t), t, S0), leibniz),
                "∂S0 of the right-hand side of (1.6) (Leibniz rule)",
                using=((sp.Derivative(S_of(S0, t), t), intake),),
                by=("1.6",),
                op="differentiate",
            ),
            Step(
                _eq(sp.Derivative(gamma_of(S0, t), t), kappa * alpha * gamma_of(S0, t) * u_of(position, t)),
                "the two sides of (1.6), differentiated in S0, are equal; ∂s/∂S0 = α γ",
                using=(
                    (sp.Derivative(gamma_of(S0, t), t), sp.Derivative(S_of(S0, t), t, S0)),
                    (sp.Derivative(S_of(S0, t), t, S0), leibniz),
                    (sp.Derivative(position, S0), alpha * gamma_of(S0, t)),
                ),
                by=(4, 5, 3),
                op="combine",
            ),
            Step(
                _eq(gamma_dot, sp.Derivative(gamma_of(S0, t), t)),
                "γ̇ is the rate of the growth stretch at fixed S0",
                premise=True,
            ),
            Step(
                sp.Eq(gamma_dot, kappa * alpha * gamma * u),
                "so γ̇ = κ α γ u, with u at the current position s(S0, t)",
                using=(
                    (gamma_dot, sp.Derivative(gamma_of(S0, t), t)),
                    (sp.Derivative(gamma_of(S0, t), t), kappa * alpha * gamma_of(S0, t) * u_of(position, t)),
                    (gamma, gamma_of(S0, t)),
                    (u, u_of(position, t)),
                ),
                by=(7, 6),
            ),
        ),
        result=sp.Eq(gamma_dot, kappa * alpha * gamma * u),
        printed=sp.Eq(gamma_dot, kappa * alpha * gamma * u),
        verdict="agrees",
        parameters=(P_kappa, P_alpha, P_gamma, P_u),
        checks=(
            _check(
                "mpmath: ∂/∂S0 of κ ∫_0^{s(S0)} u dx (1.6) by numerical differentiation of quad, for "
                "γ = 1 + c1 S0², α = 1 + c2 sin S0, u = e^{-x/2}(1 + x) (30 digits)",
                _run_local_law,
                {"kappa": (0.1, 3.0), "c1": (0.0, 1.0), "c2": (-0.5, 0.5), "S0": (0.1, 2.0)},
                tolerance=1e-20,
                precision="mpmath",
                draws=2,
            ),
        ),
    )


@chapter.register("1.8")
def nutrient_diffusion() -> Derivation:
    """Fick's law with uptake, u_t = D u_ss − Q (1.8)."""
    relation = sp.Eq(sp.Derivative(u_of(s, t), t), D * sp.Derivative(u_of(s, t), (s, 2)) - Q)
    return Derivation(
        title="Nutrient diffusion with uptake",
        section="1.2.3",
        assumptions=("Fick's law with a constant sink Q, the nutrient consumed by the tumour.",),
        steps=(Step(relation, "Fick's law of diffusion with a sink term", premise=True),),
        result=relation,
        printed=relation,
        verdict="definition",
        note="Written in the current configuration, with no transport of nutrient by the growing "
        "tissue. Where the nutrient is exhausted the sink must stop (u = 0 in the necrotic core), "
        "which the profiles (1.12) and (1.16) build in.",
    )


_PERMEATION = sp.sqrt(2 * D * u0 / Q)
_PHASE1 = u0 * (s**2 + a**2 - l**2) / a**2
_STEADY = sp.Eq(D * sp.Derivative(u_of(s), (s, 2)), Q)
_GENERAL1 = Q * s**2 / (2 * D) + _A1 + _B1 * s
_CENTRE1 = u0 - Q * l**2 / (2 * D)  # the constant A of the Phase 1 profile: its value at the centre
_SOLUTION = "the general solution"


def _bath_at_front(where: sp.Symbol) -> Step:
    """The premise u(l) = u0: the bath at the front, for the profile in the variable ``where``."""
    return Step(_eq(sp.Subs(u_of(where), where, l), u0), "the bath at the front: u(l) = u0", premise=True)


def _phase1_constants() -> tuple[Step, ...]:
    """Steps 1-6 of (1.9) and (1.9a): quasi-static (1.8), its general solution, and the constants
    fixed by no flux through the centre and the bath at the front."""
    return (
        *_quasi_static(
            _STEADY,
            "quasi-static (1.8): u_t negligible on the growth timescale",
            _eq(u_of(s), _GENERAL1),
            _SOLUTION,
        ),
        Step(
            _eq(sp.Subs(sp.Derivative(u_of(s), s), s, 0), 0),
            "no flux of nutrient through the centre: u'(0) = 0",
            premise=True,
        ),
        _bath_at_front(s),
        Step(
            _eq(_B1, sp.S.Zero),
            "u'(0) = 0 removes the odd term",
            solves=sp.Eq(sp.Subs(sp.Derivative(_GENERAL1, s), s, 0), 0),
            using=((u_of(s), _GENERAL1),),
            by=(2, 3),
        ),
        Step(
            _eq(_A1, _CENTRE1),
            "u(l) = u0 fixes the constant",
            solves=sp.Eq(sp.Subs(_GENERAL1.subs(_B1, sp.S.Zero), s, l), u0),
            using=((u_of(s), _GENERAL1), (_B1, sp.S.Zero)),
            by=(2, 4, 5),
        ),
    )


@chapter.register("1.9")
def phase1_nutrient_profile() -> Derivation:
    """Phase 1 nutrient profile u = u0 (s² + a² − l²)/a² for s ≤ l (1.9)."""
    general = Q * s**2 / (2 * D) + u0 - Q * l**2 / (2 * D)
    return Derivation(
        title="1D tumour, Phase 1: the quasi-static nutrient profile",
        section="1.2.3",
        assumptions=(
            "Diffusion is much faster than growth: (1.8) is solved at steady state, D u'' = Q.",
            "u(l) = u0 at the front (the bath) and u'(0) = 0 (no flux through the centre).",
            "The permeation length is a = √(2 D u0/Q).",
        ),
        steps=(
            *_phase1_constants(),
            Step(
                _eq(u_of(s), general),
                "the even solution with u(l) = u0",
                using=((u_of(s), _GENERAL1), (_B1, sp.S.Zero), (_A1, _CENTRE1)),
                by=(2, 5, 6),
            ),
            Step(
                _eq(u_of(s), _PHASE1),
                "write Q/(2D) = u0/a² with the permeation length a (1.9a)",
                using=((u_of(s), general), (a, _PERMEATION)),
                by=(7, "1.9a"),
            ),
            Step(
                _eq(u, sp.Piecewise((u0, s > l), (u_of(s), True))),
                "outside the front the nutrient is the bath's, u0; inside it is the profile u(s)",
                premise=True,
            ),
            Step(
                sp.Eq(u, sp.Piecewise((u0, s > l), (_PHASE1, True))),
                "the bath outside the front, the profile inside",
                using=((u, sp.Piecewise((u0, s > l), (u_of(s), True))), (u_of(s), _PHASE1)),
                by=(9, 8),
            ),
        ),
        result=sp.Eq(u, sp.Piecewise((u0, s > l), (_PHASE1, True))),
        printed=sp.Eq(u, sp.Piecewise((u0, s > l), (_PHASE1, True))),
        verdict="agrees",
        note="The text extraction scrambles the fraction u0/a² and drops the square root of "
        "a = √(2 D u0/Q); the printed profile is as derived. The profile is non-negative only for "
        "l ≤ a (Phase 1): at s = 0 it is u0 (1 − l²/a²).",
        parameters=(P_s, P_l, P_a, P_u0),
        constraints=(Constraint(l <= a, "the Phase 1 profile holds only for l <= a (no necrotic core)"),),
        checks=(
            _check(
                "SciPy BVP collocation of D u'' = Q, u'(0) = 0, u(l) = u0 (Q from a = √(2 D u0/Q))",
                _run_phase1_profile,
                {**_LINE_SPACE, "l_over_a": (0.05, 1.0)},
                extra=({"D": 1.0, "u0": 1.0, "a": 1.0, "l_over_a": 1.0},),
            ),
        ),
    )


@chapter.register("1.9a")
def permeation_length() -> Derivation:
    """Permeation length a = √(2 D u0/Q): the longest tumour the nutrient still reaches (1.9a)."""
    return Derivation(
        title="1D tumour: the permeation length of the nutrient",
        section="1.2.3",
        assumptions=("The Phase 1 profile (1.9) before a is named: u = u0 + Q (s² − l²)/(2D).",),
        steps=(
            *_phase1_constants(),
            Step(
                _eq(sp.Subs(u_of(s), (s, l), (0, a)), 0),
                "the permeation length a is the front position l at which the nutrient just vanishes at "
                "the centre, u(0) = 0",
                premise=True,
            ),
            Step(
                _eq(a, _PERMEATION),
                "u(0) = u0 − Q a²/(2D) = 0 for the front at l = a",
                solves=sp.Eq(sp.Subs(u_of(s), (s, l), (0, a)), 0),
                using=((u_of(s), _GENERAL1), (_B1, sp.S.Zero), (_A1, _CENTRE1)),
                by=(7, 2, 5, 6),
            ),
        ),
        result=sp.Eq(a, _PERMEATION),
        printed=sp.Eq(a, _PERMEATION),
        verdict="agrees",
        note="The text extraction drops the square root and the subscript of u0. For l > a the Phase "
        "1 solution would be negative at the centre: a necrotic core forms (Phase 2).",
        parameters=(P_D, P_Q, P_u0),
        checks=(
            _check(
                "brentq on l of the numeric Phase 1 BVP (Chebyshev collocation): u(0; l) = 0",
                _run_permeation,
                {"D": (0.1, 5.0), "Q": (0.1, 5.0), "u0": (0.1, 5.0)},
            ),
        ),
    )


#: α = 1 in §1.2.3: the current length s and the grown length S coincide
_NO_COMPRESSION = Step(
    _eq(s, S), "no compression (α = 1): the current and grown lengths coincide", premise=True
)
#: the crossover between the phases
_CROSSOVER = Step(_eq(l, a), "the crossover: the front at the permeation length", premise=True)
_VELOCITY1 = kappa * u0 / a**2 * (S**3 / 3 + (a**2 - l**2) * S)
_INTAKE = kappa * sp.Integral(u_of(x, t), (x, 0, s_of(S0, t)))  # the right-hand side of (1.6)
_INTAKE_S = _INTAKE.subs(s_of(S0, t), S)


@chapter.register("1.10")
def phase1_material_velocity() -> Derivation:
    """Phase 1 growth ∂t S = κ u0/a² (S³/3 + (a² − l²) S) (1.10)."""
    return Derivation(
        title="1D tumour, Phase 1: growth of the material below S",
        section="1.2.3",
        assumptions=("(1.6) with the Phase 1 profile (1.9); α = 1, so S and s coincide.",),
        steps=(
            _NO_COMPRESSION,
            Step(
                _eq(sp.Derivative(S_of(S0, t), t), _INTAKE_S),
                "(1.6) with s = S: the rate is κ times the intake over [0, S]",
                using=((sp.Derivative(S_of(S0, t), t), _INTAKE), (s_of(S0, t), S)),
                by=("1.6", 1),
            ),
            Step(
                _eq(sp.Subs(u, s, x), _PHASE1.subs(s, x)),
                "inside the tumour (x ≤ l) the profile (1.9) at the point x",
                spot={x: (0.05, 0.95), l: (1.0, 3.0)},
                by=("1.9",),
            ),
            Step(
                _eq(kappa * sp.Integral(_PHASE1.subs(s, x), (x, 0, S)), _VELOCITY1),
                "integrate the profile (1.9) over [0, S]",
                op="identity",
            ),
            Step(
                sp.Eq(sp.Derivative(S_of(S0, t), t), _VELOCITY1),
                "substitute the profile into the intake and integrate",
                using=(
                    (sp.Derivative(S_of(S0, t), t), _INTAKE_S),
                    (u_of(x, t), _PHASE1.subs(s, x)),
                    (kappa * sp.Integral(_PHASE1.subs(s, x), (x, 0, S)), _VELOCITY1),
                ),
                by=(2, 3, 4),
            ),
        ),
        result=sp.Eq(sp.Derivative(S_of(S0, t), t), _VELOCITY1),
        printed=sp.Eq(sp.Derivative(S_of(S0, t), t), _VELOCITY1),
        verdict="agrees",
        note="The extraction scatters the exponents and the fraction κ u0/a²; the printed form is "
        "as derived.",
        parameters=(P_S, P_l, P_a, P_kappa, P_u0),
        constraints=(
            Constraint(S <= l, "the material point lies inside the tumour: S <= l"),
            Constraint(l <= a, "the Phase 1 law holds only for l <= a (no necrotic core)"),
        ),
        checks=(
            _check(
                "scipy quad of κ u over [0, S], u from the numeric Phase 1 BVP (Chebyshev collocation)",
                _run_velocity1,
                {**_FRONT_SPACE, "l_over_a": (0.05, 1.0), "S_over_l": (0.05, 1.0)},
            ),
        ),
    )


_FRONT1 = kappa * u0 * l * (1 - 2 * l**2 / (3 * a**2))
#: the front as a material point: the tip S = l, moving with its material
_AT_THE_FRONT = (
    Step(_eq(S, l), "the front is the material point at the tip, S = l", premise=True),
    Step(
        _eq(l_dot, sp.Derivative(S_of(S0, t), t)),
        "the front moves with the material at the tip: l̇ = ∂t S there",
        premise=True,
    ),
)


@chapter.register("1.11")
def phase1_front_law() -> Derivation:
    """Phase 1 front law ∂t l = κ u0 l (1 − 2 l²/(3 a²)) (1.11)."""
    return Derivation(
        title="1D tumour, Phase 1: the front law",
        section="1.2.3",
        assumptions=("(1.10) at the front, S = l.",),
        steps=(
            *_AT_THE_FRONT,
            Step(
                _eq(l_dot, _FRONT1),
                "the front moves with the material at S = l: specialise (1.10) to S = l",
                using=(
                    (l_dot, sp.Derivative(S_of(S0, t), t)),
                    (sp.Derivative(S_of(S0, t), t), _VELOCITY1),
                    (S, l),
                ),
                by=(2, "1.10", 1),
            ),
        ),
        result=sp.Eq(l_dot, _FRONT1),
        printed=sp.Eq(l_dot, _FRONT1),
        verdict="agrees",
        parameters=(P_l, P_a, P_kappa, P_u0),
        constraints=(Constraint(l <= a, "the Phase 1 front law holds only for l <= a"),),
        checks=(
            _check(
                "κ ∫_0^l u, u from the numeric Phase 1 BVP (Chebyshev collocation, Clenshaw-Curtis)",
                _run_front1,
                {**_FRONT_SPACE, "l_over_a": (0.1, 1.0)},
            ),
        ),
    )


_GROWTH = sp.exp(kappa * u0 * t)
#: the definition of the front's rate
_FRONT_RATE = Step(
    _eq(l_dot, sp.Derivative(l_of(t), t)), "l̇ is the rate of the front position l(t)", premise=True
)
_SOLUTION1 = l0 * _GROWTH / sp.sqrt(1 + 2 * l0**2 * (_GROWTH**2 - 1) / (3 * a**2))
_T_CR = sp.log((3 * a**2 - 2 * l0**2) / l0**2) / (2 * kappa * u0)


@chapter.register("1.11a")
def phase1_front_solution() -> Derivation:
    """Phase 1 front l(t) = l0 e^{κu0t}/√(1 + 2 l0² (e^{2κu0t} − 1)/(3a²)), from l(0) = l0 < a (1.11a)."""
    w = sp.Function("w", positive=True)
    bernoulli = sp.Eq(sp.Derivative(w(t), t), -2 * kappa * u0 * w(t) + 4 * kappa * u0 / (3 * a**2))
    w_solution = 2 / (3 * a**2) + (1 / l0**2 - 2 / (3 * a**2)) * sp.exp(-2 * kappa * u0 * t)
    rate = sp.Derivative(l_of(t), t)
    return Derivation(
        title="1D tumour, Phase 1: the front in closed form",
        section="1.2.3",
        assumptions=("(1.11) from l(0) = l0 < a, until the front reaches a.",),
        steps=(
            _FRONT_RATE,
            Step(
                _eq(rate, _FRONT1.subs(l, l_of(t))),
                "(1.11) as an ODE for l(t)",
                using=((rate, l_dot), (l_dot, _FRONT1.subs(l, l_of(t)))),
                by=(1, "1.11"),
            ),
            Step(
                _eq(w(t), l_of(t) ** -2),
                "(1.11) is a Bernoulli equation: w = l⁻² turns it linear",
                premise=True,
            ),
            Step(
                _eq(sp.Derivative(w(t), t), sp.Derivative(l_of(t) ** -2, t).doit()),
                "the rate of w (chain rule)",
                by=(3,),
                op="differentiate",
            ),
            Step(
                bernoulli,
                "substitute (1.11): the linear equation ẇ = −2κu0 w + 4κu0/(3a²)",
                using=(
                    (sp.Derivative(w(t), t), sp.Derivative(l_of(t) ** -2, t).doit()),
                    (rate, _FRONT1.subs(l, l_of(t))),
                    (w(t), l_of(t) ** -2),
                ),
                by=(3, 2, 4),
            ),
            Step(
                _eq(w(t), w_solution),
                "its solution from w(0) = l(0)⁻² = l0⁻²",
                ode=(bernoulli, {w(0): 1 / l0**2}),
                by=(5,),
            ),
            Step(
                _eq(l_of(t), _SOLUTION1),
                "back to l = w^(−1/2)",
                using=((l_of(t), 1 / sp.sqrt(w(t))), (w(t), w_solution)),
                by=(3, 6),
            ),
        ),
        result=sp.Eq(l, _SOLUTION1),
        printed=None,
        verdict="derived",
        note="Not printed in the chapter, which gives only the ODE (1.11); derived here as a "
        "reference solution. It solves (1.11) (the last step, checked) and holds until t_cr (1.14a).",
        parameters=(P_t, P_l0, P_a, P_kappa, P_u0),
        constraints=(
            Constraint(l0 < a, "Phase 1 starts below the permeation length: l0 must be < a"),
            Constraint(
                t <= _T_CR * (1 + _SLACK),
                "the Phase 1 solution holds only until t_cr (when l reaches a); use (1.14) or front_1d after",
            ),
        ),
        checks=(
            _check(
                "SciPy ODE integration of l̇ = κ ∫_0^l u, u from the numeric BVP at every instant, stopped by "
                "the event l = a",
                _run_solution1,
                _START_SPACE,
            ),
        ),
    )


@chapter.register("1.11b")
def phase1_exponential_growth() -> Derivation:
    """Phase 1 grows exponentially, l ≈ l0 e^{κ u0 t}, only while l ≪ a (1.11b)."""
    return Derivation(
        title="1D tumour, Phase 1: exponential growth while l ≪ a",
        section="1.2.3",
        assumptions=("The closed form (1.11a); the claim below (1.11) that Phase 1 grows exponentially.",),
        steps=(
            _FRONT_RATE,
            *_exponential_while_small(
                (l, l_of, l_dot),
                _FRONT1,
                l**2 / a**2,
                kappa * u0,
                l0,
                (
                    "far below the permeation length, l ≪ a: the term in l²/a² of (1.11) is negligible",
                    "so (1.11) reads l̇ = κ u0 l: the specific rate l̇/l is the constant κ u0",
                    "integrate from l(0) = l0: exponential growth",
                ),
                (1, "1.11", 2),
                2,
                _eq(l_of(t), l0 * _GROWTH),
            ),
        ),
        result=sp.Eq(l, l0 * _GROWTH),
        printed=sp.Eq(l, l0 * _GROWTH),
        verdict="agrees",
        note="The chapter's 'Eq. (1.11) indicates an exponential growth in Phase 1' holds only in the "
        "limit l ≪ a, with relative error about l²/(3a²); near the crossover Phase 1 grows at a third "
        "of the exponential rate, so the whole of Phase 1 is not exponential.",
        parameters=(P_t, P_l0, P_kappa, P_u0),
        checks=(
            _check(
                "SciPy ODE integration of l̇ = κ ∫_0^l u with the numeric BVP, l0/a ≤ 1e-4, over a "
                "tenfold growth",
                _run_exponential,
                {**_FRONT_SPACE, "l0_over_a": (1e-5, 1e-4)},
                tolerance=1e-5,
            ),
        ),
    )


_PHASE2 = u0 * (x - (l - a)) ** 2 / a**2


@chapter.register("1.12")
def phase2_nutrient_profile() -> Derivation:
    """Phase 2 nutrient profile u = u0 (x − (l − a))²/a² on [l − a, l], 0 in the necrotic core (1.12)."""
    quadratic = Q * (x - rho) ** 2 / (2 * D)
    steady = sp.Eq(D * sp.Derivative(u_of(x), (x, 2)), Q)
    general = _GENERAL1.subs(s, x)
    slope, level = -Q * rho / D, Q * rho**2 / (2 * D)  # the constants B and A
    return Derivation(
        title="1D tumour, Phase 2: the nutrient profile with a necrotic core",
        section="1.2.3",
        assumptions=(
            "l > a: the nutrient no longer reaches the centre; u = 0 in the necrotic core x < ρ.",
            "Quasi-static D u'' = Q where u > 0, u(l) = u0.",
            "At the necrotic boundary ρ: u(ρ) = 0 and zero flux u'(ρ) = 0 (the flux −D u' is "
            "continuous and vanishes in the core); u(ρ) = 0 alone would leave ρ undetermined.",
        ),
        steps=(
            *_quasi_static(steady, "quasi-static (1.8) in the living rim", _eq(u_of(x), general), _SOLUTION),
            *_core_boundary(
                x,
                "zero flux at the necrotic boundary: the flux −D u' is continuous and vanishes in the core",
                "the nutrient is exhausted at the necrotic boundary",
            ),
            _bath_at_front(x),
            *_core_constants(general, x, (_B1, slope), (_A1, level), 6),
            Step(
                _eq(u_of(x), quadratic),
                "the profile vanishes with its slope at ρ",
                using=((u_of(x), general), (_B1, slope), (_A1, level)),
                by=(2, 6, 7),
            ),
            Step(
                _eq(rho, l - _PERMEATION),
                "u(l) = u0 places the boundary one permeation length behind the front",
                solves=sp.Eq(sp.Subs(quadratic, x, l), u0),
                using=((u_of(x), quadratic),),
                by=(8, 5),
            ),
            Step(
                _eq(rho, l - a),
                "that is ρ = l − a with the permeation length a (1.9a)",
                using=((rho, l - _PERMEATION), (a, _PERMEATION)),
                by=(9, "1.9a"),
            ),
            Step(
                _eq(u_of(x), _PHASE2),
                "with ρ = l − a and Q/(2D) = u0/a²",
                using=((u_of(x), quadratic), (rho, l - a), (a, _PERMEATION)),
                by=(8, 10, "1.9a"),
            ),
            Step(
                _eq(u, sp.Piecewise((u0, x > l), (u_of(x), x >= rho), (0, True))),
                "the bath beyond the front, the profile u(x) in the living rim, no nutrient in the necrotic "
                "core x < ρ",
                premise=True,
            ),
            Step(
                sp.Eq(u, sp.Piecewise((u0, x > l), (_PHASE2, x >= l - a), (0, True))),
                "the bath, the living rim and the necrotic core",
                using=(
                    (u, sp.Piecewise((u0, x > l), (u_of(x), x >= rho), (0, True))),
                    (rho, l - a),
                    (u_of(x), _PHASE2),
                ),
                by=(12, 10, 11),
            ),
        ),
        result=sp.Eq(u, sp.Piecewise((u0, x > l), (_PHASE2, x >= l - a), (0, True))),
        printed=sp.Eq(u, sp.Piecewise((u0, x > l), (_PHASE2, x >= l - a), (0, True))),
        verdict="agrees",
        note="The chapter names the conditions u(l) = u0 and u(l − a) = 0; these fix the quadratic "
        "only once the width a is given. The width follows from the zero-flux condition u'(l − a) = 0 "
        "(the chapter's 'u is C¹ by construction'). The extraction scrambles the fraction u0/a².",
        parameters=(P_x, P_l, P_a, P_u0),
        constraints=(Constraint(l >= a, "the Phase 2 profile holds only for l >= a (a necrotic core)"),),
        checks=(
            _check(
                "SciPy BVP collocation of D u'' = Q with u = u' = 0 at a free necrotic boundary (an unknown "
                "parameter) and u(l) = u0",
                _run_phase2_profile,
                {**_LINE_SPACE, "l_over_a": (1.05, 5.0)},
            ),
        ),
    )


@chapter.register("1.12a")
def profiles_meet() -> Derivation:
    """At l = a the Phase 1 and Phase 2 profiles coincide, u = u0 s²/a² (1.12a)."""
    meeting = u0 * s**2 / a**2
    profile = sp.Piecewise((u0, s > a), (meeting, True))
    return Derivation(
        title="1D tumour: the two profiles coincide at l = a",
        section="1.2.3",
        assumptions=("(1.9) and (1.12) at the crossover l = a.",),
        steps=(
            _CROSSOVER,
            Step(_eq(x, s), "(1.12) writes the position s of (1.9) as x", premise=True),
            Step(
                _eq(u, profile),
                "(1.9) at l = a",
                using=((u, sp.Piecewise((u0, s > l), (_PHASE1, True))), (l, a)),
                by=("1.9", 1),
            ),
            Step(
                _eq(u, profile),
                "(1.12) at l = a: the core [0, l − a) has zero width",
                using=((u, sp.Piecewise((u0, x > l), (_PHASE2, x >= l - a), (0, True))), (l, a), (x, s)),
                by=("1.12", 1, 2),
            ),
            Step(
                sp.Eq(u, profile),
                "so both phases give the same profile at l = a",
                using=((u, profile),),
                by=(3, 4),
                op="combine",
            ),
        ),
        result=sp.Eq(u, sp.Piecewise((u0, s > a), (meeting, True))),
        printed=sp.Eq(u, sp.Piecewise((u0, s > a), (meeting, True))),
        verdict="agrees",
        note="The chapter's 'the profiles (1.9) and (1.12) are identical when l = a'.",
        parameters=(P_s, P_a, P_u0),
        checks=(
            _check(
                "SciPy BVP collocation at l = a, both as the Phase 1 problem (zero flux at 0) and "
                "as the Phase 2 "
                "free-boundary problem",
                _run_profiles_meet,
                _LINE_SPACE,
            ),
        ),
    )


@chapter.register("1.13")
def phase2_front_law() -> Derivation:
    """Phase 2 front law ∂t l = κ u0 a/3, independent of l (1.13)."""
    front = _INTAKE.subs(s_of(S0, t), l)
    rim = kappa * sp.Integral(_PHASE2, (x, l - a, l))
    return Derivation(
        title="1D tumour, Phase 2: the front law",
        section="1.2.3",
        assumptions=("(1.6) at the front with the Phase 2 profile (1.12).",),
        steps=(
            _NO_COMPRESSION,
            *_AT_THE_FRONT,
            Step(
                _eq(l_dot, front),
                "(1.6) at the front: l̇ is κ times the intake over [0, l]",
                using=(
                    (l_dot, sp.Derivative(S_of(S0, t), t)),
                    (sp.Derivative(S_of(S0, t), t), _INTAKE),
                    (s_of(S0, t), S),
                    (S, l),
                ),
                by=(3, "1.6", 1, 2),
            ),
            Step(
                _eq(front, rim),
                "substitute (1.12): only the living rim [l − a, l] takes up nutrient",
                using=((u_of(x, t), sp.Piecewise((u0, x > l), (_PHASE2, x >= l - a), (0, True))),),
                spot={l: (2.0, 5.0), a: (0.2, 1.5)},
                by=("1.12",),
            ),
            Step(_eq(rim, kappa * u0 * a / 3), "the intake of the rim", op="identity"),
            Step(
                sp.Eq(l_dot, kappa * u0 * a / 3),
                "the front moves at κ times the intake of the rim",
                using=((l_dot, front), (front, rim), (rim, kappa * u0 * a / 3)),
                by=(4, 6, 5),
            ),
        ),
        result=sp.Eq(l_dot, kappa * u0 * a / 3),
        printed=sp.Eq(l_dot, kappa * u0 * a / 3),
        verdict="agrees",
        parameters=(P_a, P_kappa, P_u0),
        checks=(
            _check(
                "κ ∫_0^l u, u from the numeric free-boundary BVP (Chebyshev collocation, brentq on the flux)",
                _run_front2,
                {**_FRONT_SPACE, "l_over_a": (1.1, 6.0)},
            ),
        ),
    )


_SOLUTION2 = a + kappa * u0 * a * (t - t_cr) / 3


@chapter.register("1.14")
def phase2_front_solution() -> Derivation:
    """Phase 2 front l(t) = a + κ u0 a (t − t_cr)/3: linear growth (1.14)."""
    rate, speed = sp.Derivative(l_of(t), t), kappa * u0 * a / 3
    constant = sp.Symbol("C", real=True)
    general = speed * t + constant
    return Derivation(
        title="1D tumour, Phase 2: linear growth of the front",
        section="1.2.3",
        assumptions=("(1.13) from l(t_cr) = a.",),
        steps=(
            _FRONT_RATE,
            Step(
                _eq(rate, speed),
                "(1.13) as an ODE for l(t)",
                using=((rate, l_dot), (l_dot, speed)),
                by=(1, "1.13"),
            ),
            Step(_eq(l_of(t), general), "integrate: linear growth", ode=(sp.Eq(rate, speed), {}), by=(2,)),
            Step(
                _eq(sp.Subs(l_of(t), t, t_cr), a),
                "Phase 2 starts at the crossover t_cr, when the front is at the permeation length",
                premise=True,
            ),
            Step(
                _eq(constant, a - speed * t_cr),
                "l(t_cr) = a",
                solves=sp.Eq(sp.Subs(general, t, t_cr), a),
                using=((l_of(t), general),),
                by=(3, 4),
            ),
            Step(
                _eq(l_of(t), _SOLUTION2),
                "the front from the crossover",
                using=((l_of(t), general), (constant, a - speed * t_cr)),
                by=(3, 5),
            ),
        ),
        result=sp.Eq(l, _SOLUTION2),
        printed=sp.Eq(l, _SOLUTION2),
        verdict="agrees",
        note="Phase 2 is exactly linear in the quasi-static model (not only asymptotically).",
        parameters=(P_t, P_t_cr, P_a, P_kappa, P_u0),
        constraints=(Constraint(t >= t_cr, "the Phase 2 law holds only after the crossover: t >= t_cr"),),
        checks=(
            _check(
                "SciPy ODE integration of l̇ = κ ∫_0^l u from l(t_cr) = a, u from the numeric "
                "free-boundary BVP",
                _run_solution2,
                {**_FRONT_SPACE, "t_cr": (0.0, 5.0), "T": (0.1, 10.0)},
            ),
        ),
    )


@chapter.register("1.14a")
def crossover() -> Derivation:
    """Crossover time t_cr = ln((3a² − 2 l0²)/l0²)/(2 κ u0), when the Phase 1 front reaches a (1.14a)."""
    return Derivation(
        title="1D tumour: the crossover time t_cr",
        section="1.2.3",
        assumptions=(
            "(1.11a) from l0 < a; t_cr is 'the time at which the exponential growth ... reaches l = a'.",
        ),
        steps=(
            Step(
                _eq(sp.Subs(l_of(t), t, t_cr), a),
                "t_cr is the time at which the Phase 1 front reaches the permeation length",
                premise=True,
            ),
            Step(
                _eq(t_cr, _T_CR),
                "solve l(t_cr) = a with (1.11a)",
                solves=sp.Eq(sp.Subs(_SOLUTION1, t, t_cr), a),
                using=((l_of(t), _SOLUTION1),),
                spot={l0: (0.05, 0.95), a: (1.0, 1.0)},
                by=(1, "1.11a"),
            ),
        ),
        result=sp.Eq(t_cr, _T_CR),
        printed=sp.Eq(l_of(t_cr), a),
        verdict="agrees",
        agreement=lambda result, printed: (
            printed.lhs == l_of(t_cr) and sp.simplify(_SOLUTION1.subs(t, result.rhs) - printed.rhs) == 0
        ),
        note="The chapter defines t_cr in words only; the closed form is derived here. For l0 ≪ a, "
        "t_cr ≈ ln(3a²/l0²)/(2κu0), later than the pure exponential's ln(a/l0)/(κu0) by ln 3/(2κu0).",
        parameters=(P_l0, P_a, P_kappa, P_u0),
        constraints=(Constraint(l0 < a, "Phase 1 starts below the permeation length: l0 must be < a"),),
        checks=(
            _check(
                "the event l = a of SciPy ODE integration of l̇ = κ ∫_0^l u (numeric BVP at every instant)",
                _run_crossover,
                _START_SPACE,
            ),
        ),
    )


_FRONT_BOTH = sp.Piecewise((_SOLUTION1, t <= _T_CR), (_SOLUTION2.subs(t_cr, _T_CR), True))


@chapter.register("1.14b")
def front_both_phases() -> Derivation:
    """The 1D front across both phases: (1.11a) until t_cr, then the linear law (1.14) (1.14b)."""
    return Derivation(
        title="1D tumour: the front across both phases",
        section="1.2.3",
        assumptions=("l(0) = l0 < a; Phase 1 (1.11a) until t_cr (1.14a), Phase 2 (1.14) after.",),
        steps=(
            Step(
                _eq(l, sp.Piecewise((_L1, t <= t_cr), (_L2, True))),
                "the front is l₁, that of Phase 1, until the crossover t_cr, and l₂, that of Phase 2, after",
                premise=True,
            ),
            Step(_eq(_L1, l), "l₁: the front l of Phase 1, from l(0) = l0 (1.11a)", premise=True),
            Step(
                _eq(_L1, _SOLUTION1),
                "Phase 1 (1.11a)",
                using=((_L1, l), (l, _SOLUTION1)),
                by=(2, "1.11a"),
            ),
            Step(_eq(_L2, l), "l₂: the front l of Phase 2, from l(t_cr) = a (1.14)", premise=True),
            Step(
                _eq(_L2, _SOLUTION2),
                "Phase 2 (1.14)",
                using=((_L2, l), (l, _SOLUTION2)),
                by=(4, "1.14"),
            ),
            Step(
                sp.Eq(l, _FRONT_BOTH),
                "the two branches, with the crossover time t_cr of (1.14a)",
                using=(
                    (l, sp.Piecewise((_L1, t <= t_cr), (_L2, True))),
                    (_L1, _SOLUTION1),
                    (_L2, _SOLUTION2),
                    (t_cr, _T_CR),
                ),
                by=(1, 3, 5, "1.14a"),
            ),
        ),
        result=sp.Eq(l, _FRONT_BOTH),
        printed=None,
        verdict="derived",
        note="Not printed in the chapter as one formula: assembled from (1.11a), (1.14a) and (1.14). "
        "Exponential only while l ≪ a (1.11b); exactly linear after t_cr. The front is C¹ at t_cr "
        "(1.14c).",
        parameters=(P_t, P_l0, P_a, P_kappa, P_u0),
        constraints=(Constraint(l0 < a, "Phase 1 starts below the permeation length: l0 must be < a"),),
        checks=(
            _check(
                "SciPy ODE integration of l̇ = κ ∫_0^l u with the numeric BVP at every instant, the phase "
                "switched by the event l = a",
                _run_front_both,
                _START_SPACE,
            ),
        ),
    )


@chapter.register("1.14c")
def speed_at_crossover() -> Derivation:
    """At l = a the front speed is continuous, κ u0 a/3; its acceleration jumps to 0 (1.14c)."""
    return Derivation(
        title="1D tumour: what happens at l = a",
        section="1.2.3",
        assumptions=("(1.11) and (1.13) at l = a; the profiles meet there (1.12a).",),
        steps=(
            _CROSSOVER,
            Step(
                _eq(l_dot, kappa * u0 * a / 3),
                "the Phase 1 speed (1.11) at l = a",
                using=((l_dot, _FRONT1), (l, a)),
                by=("1.11", 1),
            ),
            Step(
                sp.Eq(l_dot, kappa * u0 * a / 3),
                "the Phase 2 speed (1.13) is the same: continuous at l = a, κ u0 a/3 from both sides",
                using=((l_dot, kappa * u0 * a / 3),),
                by=(2, "1.13"),
                op="combine",
            ),
        ),
        result=sp.Eq(l_dot, kappa * u0 * a / 3),
        printed=sp.Eq(l_dot, kappa * u0 * a / 3),
        verdict="agrees",
        note="The front speed and the profile u are continuous at l = a, so l(t) is C¹; the "
        "acceleration jumps from −(κu0)² a/3 to 0, so l(t) is not C².",
        parameters=(P_a, P_kappa, P_u0),
        checks=(
            _check(
                "κ ∫ u from the numeric BVP at l = a: the Phase 1 problem and the free-boundary problem",
                _run_speed_at_crossover,
                _FRONT_SPACE,
            ),
        ),
    )
