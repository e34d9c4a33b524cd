"""(1.51): the Eshelby-stress growth law, the Eshelby stress, homeostasis and passive layers."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import sympy as sp

from ..._checks import sampled_check as _check
from ..._derivation import Derivation, Step, chapter, definition
from ..._derivation import unevaluated_eq as _eq
from ..._numeric import Parameter
from ...symbols import A_mat as _A
from ...symbols import E_mat as _E
from ...symbols import E_star_mat as _Es
from ...symbols import G_dot_mat as _Gd
from ...symbols import G_mat as _G
from ...symbols import K_mat as _K
from ...symbols import T_active as _T_ACTIVE
from ...symbols import T_passive as _T_PASSIVE
from ...symbols import W_A_mat as _W_A
from ...symbols import (  # defined once there
    alpha,
    alpha_dot,
    k,
    lambda_,
    mu,
    omega,
    shown,
    sigma_star,
    t,
)
from ...symbols import eps_star_strains as eps_s
from ...symbols import eps_strains as eps
from ...symbols import lambda_inf as _LAMBDA_INF
from ...symbols import p_any as _p
from ._common import (
    _F_DOT,
    _INF,
    _NEO,
    _NEO_ESHELBY,
    W_,
    W_s,
    _h,
    _root,
    alpha_t,
    e_diff,
    e_star,
    f_gap,
    f_t,
    g_dot,
    g_t,
    gamma,
    gamma_0,
    gamma_inf,
    gap_rate_steps,
    growth_rate_step,
    k_E,
    kinematic_step,
    load_bar,
    load_growth_steps,
    mu_p,
    phi_p,
    remainder,
    stretch_rate_step,
    t_1,
    t_1s,
    uniaxial_step,
)
from ._point import (
    _along,
    _complex_step_gradient,
    _fd_point,
    _mooney_energy,
    _neo_energy,
    _Point,
    _simulate,
    _uniaxial_numeric,
)

# ======================================================================= (1.51) the Eshelby law


@chapter.register("1.51")
def eshelby_growth_law() -> Derivation:
    """The Eshelby-stress growth law Ġ = K (E − E*) G (1.51)."""
    relation = _eq(_Gd, _K * (_E - _Es) * _G)
    return definition(
        "Growth driven by the Eshelby stress",
        "1.3.4",
        relation,
        "the growth law of Ambrosi and Guana (2007)",
        note="Stated. The chapter does not define the Eshelby stress; (1.51a) does, with its sign.",
        assumptions=("K constant coefficients, E* the homeostatic Eshelby stress; E defined in (1.51a).",),
    )


@chapter.register("1.51a")
def eshelby_stress() -> Derivation:
    """The Eshelby stress E = W 1 − Aᵀ P_r, P_r = ∂W/∂A − p A⁻ᵀ (1.51a)."""
    relation = _eq(_E, W_ * sp.Identity(3) - _A.T * (_W_A - _p * _A.inverse().T))
    return definition(
        "The Eshelby stress and its sign convention",
        "1.3.4",
        relation,
        "Eshelby's energy-momentum tensor, relative to the grown configuration",
        note="A definition the chapter leaves implicit. E = W 1 − M_r with the Mandel stress M_r = Aᵀ P_r "
        "of (1.61). Sign convention: Eshelby's original W 1 − Fᵀ P; some authors use the opposite sign "
        "(Aᵀ P_r − W 1), with which (1.51) and (1.50) agree with the same sign of K. With this one, "
        "E ≈ −T for small strains (1.51b, 1.51c): the chapter's 'coincides with (1.50) up to a sign'.",
        assumptions=(
            "W(A) per unit volume of the grown (stress-free) configuration, ρ_r = 1; P_r the first Piola "
            "stress relative to it, with the pressure p of incompressibility, so that T = P_r Aᵀ (J_A = 1).",
        ),
    )


def _run_eshelby_diagonal(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    rng = np.random.default_rng(int(1e6 * p["seed"]))
    energy = _mooney_energy(p["C1"], p["C2"])
    values = []
    for _ in range(2):  # the state and the homeostatic state
        s1, s2 = rng.uniform(0.6, 1.6, 2)
        A = np.diag([s1, s2, 1 / (s1 * s2)])
        pressure = rng.uniform(-2, 2)
        P_r = _complex_step_gradient(energy, A) - pressure * np.linalg.inv(A).T
        T = P_r @ A.T  # (1.48)
        E = float(energy(A).real) * np.eye(3) - A.T @ P_r  # (1.51a)
        values.append((T, E, float(energy(A).real)))
    (T, E, W), (Ts, Es, Ws) = values
    closed = [d.twin(t1=T[i, i], t1_star=Ts[i, i], W=W, W_star=Ws) for i in range(3)]
    return closed, [E[i, i] - Es[i, i] for i in range(3)]


def _diagonal_state(before: int, homeostatic: bool = False) -> tuple[sp.Matrix, sp.MatrixSymbol, tuple]:
    """A diagonal incompressible state, its Piola stress, and the steps (numbered after ``before``)
    that give (Aᵀ P_r)11 = T11 there: A, T diagonal, P_r = J_A T A⁻ᵀ with J_A = 1."""
    tail = "_star" if homeostatic else ""
    star, mark = ("^*", "*") if homeostatic else ("", "")
    a1, a2 = sp.symbols(f"a1{tail} a2{tail}", positive=True)
    A = sp.ImmutableMatrix(sp.diag(a1, a2, 1 / (a1 * a2)))
    lateral = sp.symbols(f"T2{tail} T3{tail}", real=True)
    T = sp.ImmutableMatrix(sp.diag(t_1s if homeostatic else t_1, *lateral))
    P_r = sp.MatrixSymbol(f"P_r{star}", 3, 3)
    where = " at the homeostatic state" if homeostatic else ""
    J = r"J_{A^*}" if homeostatic else "J_A"
    steps = (
        Step(
            _eq(sp.Determinant(A), 1),
            f"incompressible diagonal A{mark}{where}: J = det A{mark} = 1",
            display=rf"{J} = \det\mathbf{{A}}{star} = 1",
            op="identity",
        ),
        Step(
            _eq(P_r, sp.Determinant(A) * T * A.inv().T),
            f"T{mark} = J⁻¹ P{mark}_r A{mark}ᵀ: the Piola stress of the grown configuration{where}",
            display=rf"\mathbf{{P}}{star}_r = {J}\,\mathbf{{T}}{star}"
            rf"\big(\mathbf{{A}}{star}\big)^{{-\mathsf{{T}}}}",
            premise=True,
        ),
        Step(
            _eq(sp.MatMul(A.T, P_r, evaluate=False)[0, 0], T[0, 0]),
            f"(A{mark}ᵀ P{mark}_r)11 = J (A{mark}ᵀ T{mark} (A{mark})⁻ᵀ)11 = T{mark}11: J = 1 and diagonal "
            "matrices commute",
            display=rf"\big(\mathbf{{A}}^{{{mark}\mathsf{{T}}}}\mathbf{{P}}{star}_r\big)_{{11}}"
            rf" = T{star}_{{11}}",
            using=((sp.Determinant(A), sp.S.One),),
            by=(before + 1, before + 2),
        ),
    )
    return A, P_r, steps


@chapter.register("1.51b")
def eshelby_diagonal() -> Derivation:
    """Diagonal incompressible A: E − E* = −(T − T*) + (W − W*) 1, exactly (1.51b)."""
    (A, P_r, steps_at), (A_s, P_s, steps_s) = _diagonal_state(0), _diagonal_state(3, homeostatic=True)
    entry, entry_s = sp.MatMul(A.T, P_r, evaluate=False)[0, 0], sp.MatMul(A_s.T, P_s, evaluate=False)[0, 0]
    definition_51a = (W_ - entry) - (W_s - entry_s)
    return Derivation(
        title="Eshelby against Cauchy stress for diagonal incompressible growth",
        section="1.3.4",
        assumptions=("(1.51a) with A and T diagonal (so G diagonal), J_A = 1; any isotropic W, any p.",),
        steps=(
            *steps_at,
            *steps_s,
            Step(
                _eq(e_diff, definition_51a),
                "E = W 1 − Aᵀ P_r (1.51a), entry 11, at the state and at the homeostatic state",
                display=r"E_{11} - E^*_{11} = \big(W - (\mathbf{A}^{\mathsf{T}}\mathbf{P}_r)_{11}\big)"
                r" - \big(W^* - (\mathbf{A}^{*\mathsf{T}}\mathbf{P}^*_r)_{11}\big)",
                premise=True,
            ),
            Step(
                _eq(e_diff, -(t_1 - t_1s) + W_ - W_s),
                "so E = W 1 − T, entry by entry, at the state and at the homeostatic state",
                using=((e_diff, definition_51a), (entry, t_1), (entry_s, t_1s)),
                by=(7, 3, 6),
            ),
        ),
        result=sp.Eq(e_diff, -(t_1 - t_1s) + W_ - W_s),
        printed=sp.Eq(e_diff, -(t_1 - t_1s) + W_ - W_s),
        verdict="agrees",
        note="Exact for diagonal A; the remainder (W − W*) 1 is second order in the strains (1.51c). The "
        "same holds for every diagonal entry (the check tests all three).",
        parameters=(
            Parameter(t_1, meaning="T11 (any real)"),
            Parameter(t_1s, meaning="homeostatic T*11 (any real)"),
            Parameter.of(W_),
            Parameter.of(W_s),
        ),
        checks=(
            _check(
                "numpy: Mooney-Rivlin W(A), ∂W/∂A by complex steps at random diagonal incompressible A, A* "
                "and random pressures; E from its definition, T from (1.48)",
                _run_eshelby_diagonal,
                {"seed": (0.0, 1.0), "C1": (0.1, 2.0), "C2": (0.0, 1.0)},
                tolerance=1e-12,
                # the float64 reference's own accuracy: E − E* is a difference of terms up to about
                # 10 (1 + C1 + C2), which rounding leaves 1e-15 apart; a draw (seed 0) where the
                # difference nearly cancels, −1.6e-4, was 8.9e-16 off (5.6e-12 relative)
                atol=lambda p: 1e-13 * (1.0 + p["C1"] + p["C2"]),
            ),
        ),
    )


def _run_eshelby_small(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    import mpmath

    rng = np.random.default_rng(int(1e6 * p["seed"]))
    strains = [float(x) for x in rng.uniform(-1, 1, 4)]
    pressures = [float(x) for x in rng.uniform(-2, 2, 2)]
    # R = O(h²) = 1e-50 out of terms O(1), and R/h² carries a relative O(h) remainder: at h = 1e-15 it
    # reached 1.2e-12 where the quadratic difference nearly cancels (C2 = 0, seed 0.02), over the
    # tolerance
    with mpmath.workdps(120):
        c1, c2 = mpmath.mpf(p["C1"]), mpmath.mpf(p["C2"])
        h = mpmath.mpf(10) ** -25

        def energy(A: Any) -> Any:  # Mooney-Rivlin W(A), A an mpmath matrix
            B = A * A.T
            first = sum(B[i, i] for i in range(3))
            second = (first**2 - sum((B * B)[i, i] for i in range(3))) / 2
            return c1 * (first - 3) + c2 * (second - 3)

        def stresses(e1: Any, e2: Any, pressure: Any) -> tuple[Any, Any]:
            """E11 and T11 from their definitions (1.51a), (1.48): ∂W/∂A entry by entry."""
            A = mpmath.diag([1 + e1, 1 + e2, 1 / ((1 + e1) * (1 + e2))])
            grad = mpmath.matrix(3, 3)
            for i in range(3):
                for j in range(3):

                    def along(x: Any, i: int = i, j: int = j) -> Any:
                        shifted = A.copy()
                        shifted[i, j] += x
                        return energy(shifted)

                    grad[i, j] = mpmath.diff(along, 0)
            P_r = grad - pressure * (A**-1).T
            E = energy(A) * mpmath.eye(3) - A.T * P_r
            return E[0, 0], (P_r * A.T)[0, 0]

        E, T = stresses(h * strains[0], h * strains[1], pressures[0])
        E_s, T_s = stresses(h * strains[2], h * strains[3], pressures[1])
        reference = ((E - E_s) + (T - T_s)) / h**2  # R/h² from the definitions
        closed = d.twin.mp(
            mu=2 * (c1 + c2),
            epsilon1=strains[0],
            epsilon2=strains[1],
            epsilon1_star=strains[2],
            epsilon2_star=strains[3],
        )
    return closed, reference


@chapter.register("1.51c")
def eshelby_small_strain() -> Derivation:
    """Small strains: E − E* = −(T − T*) + O(ε²), remainder 2µ(ε1² + ε1ε2 + ε2²) − (…)* (1.51c)."""
    A = sp.diag(1 + _h * eps[0], 1 + _h * eps[1], 1 / ((1 + _h * eps[0]) * (1 + _h * eps[1])))
    B = A * A.T
    first = B.trace()
    energy = mu / 2 * (first - 3)
    quadratic = 2 * mu * (eps[0] ** 2 + eps[0] * eps[1] + eps[1] ** 2)
    quadratic_s = quadratic.subs({eps[0]: eps_s[0], eps[1]: eps_s[1]}, simultaneous=True)
    energy_s = energy.subs({eps[0]: eps_s[0], eps[1]: eps_s[1]}, simultaneous=True)
    exact = sp.Function("R", real=True)(_h)  # the remainder at strain size h, exactly
    leading = sp.Limit(exact / _h**2, _h, 0)
    return Derivation(
        title="Small deformations: the Eshelby law is the Cauchy law with the opposite sign",
        section="1.3.4",
        assumptions=(
            "(1.51b); A = diag(1 + hε1, 1 + hε2, ·) incompressible, h → 0; neo-Hookean W = µ/2 (I1 − 3) "
            "for the expansion, µ the shear modulus (any isotropic W with µ = 2(W₁ + W₂) at I1 = I2 = 3 in "
            "the check).",
        ),
        steps=(
            Step(
                _eq(exact, e_diff + (t_1 - t_1s)),
                "R(h) := (E − E*)11 + (T − T*)11 at the strains h ε, h ε*",
                premise=True,
            ),
            Step(
                _eq(exact, W_ - W_s),
                "R(h) = W − W* by (1.51b)",
                using=((exact, e_diff + (t_1 - t_1s)), (e_diff, -(t_1 - t_1s) + W_ - W_s)),
                by=(1, "1.51b"),
            ),
            Step(
                _eq(W_, energy),
                "W = µ/2 (I1 − 3), I1 = tr A Aᵀ, at A = diag(1 + hε1, 1 + hε2, ·)",
                premise=True,
            ),
            Step(_eq(W_s, energy_s), "likewise W* at the homeostatic strains h ε*", premise=True),
            Step(
                _eq(exact, energy - energy_s),
                "R(h) in the strains",
                using=((W_, energy), (W_s, energy_s)),
                by=(3, 4, 2),
            ),
            Step(
                _eq(leading, quadratic - quadratic_s),
                "W has no term linear in h (the stress-free state minimises W), so R(h)/h² has a limit",
                by=(5,),
                op="limit",
            ),
            Step(
                _eq(remainder, _h**2 * leading),
                "R := h² lim R(h)/h²: the remainder to leading order in h",
                premise=True,
            ),
            Step(
                sp.Eq(remainder / _h**2, quadratic - quadratic_s),
                "so R/h² is, to leading order in h, the difference of the quadratic energies",
                using=((remainder, _h**2 * leading), (leading, quadratic - quadratic_s)),
                by=(7, 6),
            ),
        ),
        result=sp.Eq(remainder / _h**2, quadratic - quadratic_s),
        printed=sp.Eq(remainder / _h**2, quadratic - quadratic_s),
        verdict="agrees",
        note="So E − E* = −(T − T*) + O(h²) while T − T* = O(h): to first order (1.51) is (1.50) with K "
        "replaced by −K, the chapter's 'up to a sign' (Ambrosi and Guana). The remainder is second "
        "order, relative size O(h), and does not vanish in general (for W ≠ W*). The sign matters: "
        "with the same K the two laws have opposite stability (1.50b, 1.51d).",
        parameters=(
            Parameter(mu, 0, _INF, meaning="shear modulus mu > 0"),
            *(Parameter.of(s) for s in (*eps, *eps_s)),
        ),
        checks=(
            _check(
                "mpmath at 120 digits: (E − E*) + (T − T*) of a Mooney-Rivlin solid from the definitions "
                "(1.51a), (1.48), ∂W/∂A by mpmath.diff, random pressures, strains h ε with h = 1e-25, "
                "over h², µ = 2(C1 + C2)",
                _run_eshelby_small,
                {"seed": (0.0, 1.0), "C1": (0.1, 2.0), "C2": (0.0, 1.0)},
                tolerance=1e-12,
                precision="mpmath",
            ),
        ),
    )


def _eshelby_path_steps(before: int, f: sp.Symbol = e_diff) -> tuple[Step, ...]:
    """The Eshelby stress on the uniaxial path: the premises W(α), T11(α), e* and the step
    f = E11 − E*11 = e(α) − e* by (1.51b), numbered after ``before``; ``f`` either E11 − E*11 itself or a
    symbol f := E11 − E*11 (a premise, step ``before``)."""
    own = f != e_diff
    path = (
        Step(
            _eq(W_, mu / 2 * (alpha**2 + 2 / alpha - 3)),
            "W = µ/2 (I1 − 3) on the uniaxial path A = diag(α, α^−½, α^−½)",
            premise=True,
        ),
        uniaxial_step(t_1),
        Step(
            _eq(e_star, W_s - t_1s),
            "the homeostatic Eshelby stress e* = E*11 = W* − T*11 (1.51b at the homeostatic state)",
            premise=True,
        ),
    )
    first = before + 1
    return (
        *path,
        Step(
            _eq(f, _NEO_ESHELBY - e_star),
            "E11 − E*11 = (W − T11) − (W* − T*11) by (1.51b), on the path: e(α) − e*",
            using=(
                *(((f, e_diff),) if own else ()),
                (e_diff, -(t_1 - t_1s) + W_ - W_s),
                (W_, mu / 2 * (alpha**2 + 2 / alpha - 3)),
                (t_1, _NEO),
                (t_1s, W_s - e_star),
            ),
            by=(*((before,) if own else ()), "1.51b", first, first + 1, first + 2),
        ),
    )


def _run_eshelby_rate(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    point = _fd_point(p["mu"])
    rate = math.copysign(p["k_abs"], p["k_sign"])
    target = p["e_star_over_mu"] * p["mu"]
    if abs(point.eshelby(p["lambda"]) - target) < 1e-3 * p["mu"]:  # not at the equilibrium itself
        target -= 0.1 * p["mu"]
    end = 0.3 / (p["k_abs"] * p["mu"])
    run = _simulate(point, "eshelby", "displacement", p["lambda"], (rate, 0.0), target, 1.0, np.array([end]))
    # the unstable sign runs away in finite time: stop well before, while g is within a factor 2
    while run["escaped"] is not None or not 0.5 < run["g"][-1] < 2.0:
        end = 0.5 * (run["escaped"] or end)
        run = _simulate(
            point, "eshelby", "displacement", p["lambda"], (rate, 0.0), target, 1.0, np.array([end])
        )
    offsets = [abs(point.eshelby(p["lambda"] / x) - target) for x in (1.0, run["g"][-1])]
    closed = _along(run["sol"], 0.0, end, lambda y: d.twin(k_E=rate, mu=p["mu"], alpha=p["lambda"] / y[0]))
    return closed, math.log(offsets[1] / offsets[0])


@chapter.register("1.51d")
def eshelby_displacement_rate() -> Derivation:
    """Displacement control, (1.51): d ln|E11 − e*|/dt = k_E µ(α² + 2/α), stable only for k_E < 0 (1.51d)."""
    f = f_gap
    return Derivation(
        title="Eshelby law, displacement control: homeostasis attracts only with the opposite sign of K",
        section="1.3.4",
        assumptions=(
            "The material point of (1.50a) with ġ = k_E (E11 − e*) g, K = k_E e1⊗e1, λ prescribed.",
        ),
        steps=(
            Step(
                _eq(g_dot, k_E * e_diff * gamma),
                "(1.51) on G = diag(g, 1, 1) with K = k_E e1⊗e1: ġ = k_E (E11 − E*11) g",
                premise=True,
            ),
            kinematic_step(),
            *gap_rate_steps(),
            Step(_eq(f, e_diff), "f := E11 − E*11, the distance from homeostasis", premise=True),
            *_eshelby_path_steps(7, f),
            stretch_rate_step(2, 3, 4),
            Step(
                _eq(_F_DOT, sp.diff(_NEO_ESHELBY, alpha) * alpha_dot),
                "differentiated (e* constant): ḟ = e'(α) α̇, e'(α) = −µ(α + 2/α²) < 0",
                using=(
                    (_F_DOT, sp.Derivative(f_t, t)),
                    (f_t, _NEO_ESHELBY.subs(alpha, alpha_t) - e_star),
                    (alpha_dot, sp.Derivative(alpha_t, t)),
                    (alpha, alpha_t),
                ),
                by=(11, 5, 4),
                op="differentiate",
            ),
            Step(
                sp.Eq(omega, k_E * mu * (alpha**2 + 2 / alpha)),
                "with ġ = k_E f g and λ = α g: ω = −k_E α e'(α), of the sign of k_E",
                using=(
                    (omega, _F_DOT / f),
                    (_F_DOT, sp.diff(_NEO_ESHELBY, alpha) * alpha_dot),
                    (alpha_dot, -lambda_ * g_dot / gamma**2),
                    (g_dot, k_E * e_diff * gamma),
                    (e_diff, f),
                    (lambda_, alpha * gamma),
                ),
                by=(6, 13, 12, 1, 7, 2),
            ),
        ),
        result=sp.Eq(omega, k_E * mu * (alpha**2 + 2 / alpha)),
        printed=None,
        verdict="derived",
        note="Not printed in the chapter, which reports in words the convergence to homeostasis under "
        "displacement control. That holds for "
        "k_E < 0, the sign that makes (1.51) ≈ (1.50) with k > 0 (1.51c); with k_E > 0 the homeostatic "
        "state repels (the Eshelby stress grows with g, where the Cauchy stress falls). At α = 1 the "
        "two rates agree to first order: 3k_E µ against −3kµ.",
        parameters=(
            Parameter.of(k_E),
            Parameter.of(mu),
            Parameter.of(alpha),
        ),
        checks=(
            _check(
                "SciPy ODE integration of ġ = k_E(E11 − e*)g with E11 from its definition by "
                "complex-step ∂W/∂A; "
                "ln|E11 − e*| at the ends against ∫ ω(α(t)) dt",
                _run_eshelby_rate,
                {
                    "lambda": (0.7, 1.5),
                    "e_star_over_mu": (-1.0, 1.0),
                    "mu": (0.3, 3.0),
                    "k_abs": (0.2, 2.0),
                    "k_sign": (-1.0, 1.0),
                },
                tolerance=1e-8,
            ),
        ),
    )


def _run_eshelby_load(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    load, target = p["sigma_over_mu"] * p["mu"], p["e_star_over_mu"] * p["mu"]
    rate = math.copysign(p["k_abs"], p["k_sign"])
    times = np.array([0.3, 1.0]) / (p["k_abs"] * p["mu"])
    run = _simulate(_fd_point(p["mu"]), "eshelby", "load", load, (rate, 0.0), target, p["g0"], times)
    a = chapter["1.2b"].twin(sigma=load, mu=p["mu"])  # the elastic stretch under the load (1.2b)
    closed = d.twin(gamma_0=p["g0"], k_E=rate, mu=p["mu"], alpha=a, e_star=target, t=times)
    return closed, run["g"]


@chapter.register("1.51e")
def eshelby_load_growth() -> Derivation:
    """Load control, (1.51): g = g₀ exp(k_E (e(α) − e*) t), α fixed by the load: no homeostasis (1.51e)."""
    drive = _NEO_ESHELBY - e_star
    law = sp.Eq(sp.Derivative(g_t, t), k_E * drive * g_t)
    solution = gamma_0 * sp.exp(k_E * drive * t)
    return Derivation(
        title="Eshelby law, load control: ever-growing or vanishing",
        section="1.3.4",
        assumptions=("The material point of (1.51d), but T11 = σ prescribed: α = α(σ) is constant.",),
        steps=(
            Step(
                _eq(g_dot, k_E * e_diff * gamma),
                "(1.51) on G = diag(g, 1, 1) with K = k_E e1⊗e1: ġ = k_E (E11 − E*11) g",
                premise=True,
            ),
            growth_rate_step(),
            *_eshelby_path_steps(2),
            *load_growth_steps(
                law,
                solution,
                k_E * e_diff * gamma,
                (e_diff, drive),
                ("E11 = e(α) is fixed with α by the load: a linear ODE", "the linear ODE with g(0) = g₀"),
                (2, 1, 6),
                7,
            ),
        ),
        result=sp.Eq(gamma, solution),
        printed=sp.Eq(gamma, solution),
        verdict="agrees",
        note="The chapter's divergent (ever-growing) case under prescribed load: unless e(α(σ)) = e* "
        "exactly, g grows or resorbs exponentially, for either sign of k_E.",
        parameters=(
            Parameter.of(gamma_0),
            Parameter.of(k_E),
            Parameter.of(mu),
            Parameter(alpha, 0, _INF, meaning="elastic stretch alpha > 0 set by the load"),
            Parameter.of(e_star),
            Parameter.of(t),
        ),
        checks=(
            _check(
                "SciPy ODE integration of ġ = k_E(E11 − e*)g, α from T11(α) = σ by brentq and E11 "
                "from its definition "
                "(complex steps); α for the closed form from (1.2b)",
                _run_eshelby_load,
                {
                    "sigma_over_mu": (-0.8, 2.0),
                    "e_star_over_mu": (-1.0, 1.0),
                    "mu": (0.3, 3.0),
                    "k_abs": (0.2, 2.0),
                    "k_sign": (-1.0, 1.0),
                    "g0": (0.5, 2.0),
                },
                tolerance=1e-8,
            ),
        ),
    )


def _run_layers(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    energy_a, energy_p = _neo_energy(p["mu"]), _neo_energy(p["mu_p"])
    model = _Point(
        lambda a: _uniaxial_numeric(energy_a, a)[0],
        lambda a: _uniaxial_numeric(energy_a, a)[1],
        passive=lambda a: _uniaxial_numeric(energy_p, a)[0],
        fraction=p["phi"],
    )
    load, target = p["sigma_bar_over_mu"] * p["mu"], p["sigma_star_over_mu"] * p["mu"]
    # late enough: g at 60/(kµ) and 90/(kµ) must agree to 1e-9, else both times are doubled (the
    # decay is slow for some layers: at σ̄ = 0, t*/µ = 0.25, φ = 0.75, µ/µ_p = 3, g at 60/(kµ) was
    # still 6e-8 from its limit)
    late = 60.0 / (p["k"] * p["mu"])
    for _ in range(5):
        run = _simulate(
            model, "cauchy", "load", load, (p["k"], 0.0), target, 1.0, np.array([late, 1.5 * late])
        )
        g = np.asarray(run["g"], dtype=float)
        if abs(g[1] - g[0]) <= 1e-9 * abs(g[1]):
            break
        late *= 2.0
    closed = d.twin(sigma_bar=load, sigma_star=target, phi_p=p["phi"], mu=p["mu"], mu_p=p["mu_p"])
    return closed, g[1]


@chapter.register("1.51f")
def passive_layer_equilibrium() -> Derivation:
    """A passive layer in parallel restores homeostasis under load: g∞ = λ∞/α*(t*) (1.51f)."""
    passive_stretch = _root((load_bar - phi_p * sigma_star) / (1 - phi_p), mu_p)
    active = _root(sigma_star)
    lam = _LAMBDA_INF
    passive_load = _T_PASSIVE
    passive_root = _root(passive_load, mu_p)
    active_load = _T_ACTIVE
    return Derivation(
        title="An active and a passive layer in parallel under load: homeostasis is reached",
        section="1.3.4",
        assumptions=(
            "An active layer (area fraction φ, modulus µ, ġ = k(T11 − t*)g) glued to a passive one "
            "(1 − φ, µ_p, no growth), sharing the total stretch λ; the mean stress φ T_a + (1 − φ) T_p = "
            "σ̄ prescribed. Neo-Hookean layers.",
        ),
        steps=(
            Step(
                _eq(phi_p * active_load + (1 - phi_p) * passive_load, load_bar),
                "the layers share the load: the mean stress φ T_a + (1 − φ) T_p = σ̄ is prescribed",
                premise=True,
            ),
            Step(
                _eq(g_dot, k * (active_load - sigma_star) * gamma),
                "the active layer grows by (1.50): ġ = k (T_a − t*) g",
                premise=True,
            ),
            Step(_eq(g_dot, 0), "a steady state of the growth: ġ = 0", premise=True),
            uniaxial_step(
                passive_load,
                mu_p,
                lambda_,
                "the passive layer (modulus µ_p, no growth: its elastic stretch is λ), neo-Hookean",
            ),
            uniaxial_step(active_load, reason="the active layer, neo-Hookean, at its elastic stretch α"),
            kinematic_step(),
            Step(_eq(lambda_, lam), "λ∞: the shared stretch at that steady state", premise=True),
            Step(_eq(gamma, gamma_inf), "g∞: the active layer's growth stretch there", premise=True),
            Step(
                _eq(active_load, sigma_star),
                "ġ = 0 with k, g > 0: the active layer is at the homeostatic stress",
                solves=sp.Eq(g_dot, k * (active_load - sigma_star) * gamma),
                using=((g_dot, sp.S.Zero),),
                by=(2, 3),
                op="solve",
            ),
            Step(
                _eq(passive_load, (load_bar - phi_p * sigma_star) / (1 - phi_p)),
                "so the load balance leaves the passive layer this stress",
                solves=sp.Eq(phi_p * active_load + (1 - phi_p) * passive_load, load_bar),
                using=((active_load, sigma_star),),
                by=(1, 9),
                op="solve",
            ),
            Step(
                _eq(mu_p * (lam**2 - 1 / lam), passive_load),
                "the passive layer (no growth) at the stretch λ∞",
                using=((lambda_, lam),),
                by=(7, 4),
            ),
            Step(
                _eq(lam, passive_root),
                "λ∞ is the neo-Hookean root (1.2b) for the passive stress and µ_p",
                solves=sp.Eq(mu_p * (lam**2 - 1 / lam), passive_load),
                by=(11,),
                op="solve",
            ),
            Step(
                _eq(_NEO, sigma_star),
                "the active layer's elastic stretch satisfies µ(α² − 1/α) = t*",
                using=((active_load, sigma_star),),
                by=(5, 9),
            ),
            Step(
                _eq(alpha, active),
                "its positive root α*(t*): (1.2b) with σ = t*",
                solves=sp.Eq(_NEO, sigma_star),
                by=(13, "1.2b"),
                op="solve",
            ),
            Step(
                _eq(gamma_inf, lam / active),
                "the active layer's elastic stretch λ∞/g∞ = α*(t*)",
                solves=sp.Eq(lam / gamma_inf, active),
                using=((alpha, active), (lambda_, lam), (gamma, gamma_inf)),
                by=(14, 7, 8, 6),
                op="solve",
            ),
            Step(
                sp.Eq(gamma_inf, passive_stretch / active),
                "so the active layer stops growing at, with the passive stress of the load balance",
                using=(
                    (gamma_inf, lam / active),
                    (lam, passive_root),
                    (passive_load, (load_bar - phi_p * sigma_star) / (1 - phi_p)),
                ),
                by=(10, 12, 15),
            ),
        ),
        result=sp.Eq(gamma_inf, passive_stretch / active),
        printed=sp.Eq(gamma_inf, passive_stretch / active),
        display=sp.Eq(
            gamma_inf,
            shown(
                "layers_51f",
                r"\frac{\alpha_{\mu_p}\big((\bar{\sigma} - \phi\, t^{*})/(1 - \phi)\big)}"
                r"{\alpha_{\mu}(t^{*})},\quad \alpha_{\mu}(s) \text{ the positive root of }"
                r" \mu(\alpha^2 - 1/\alpha) = s \text{ (1.2b)}",
                "α_µp((σ̄ − φ t*)/(1 − φ)) / α_µ(t*)",
            ),
        ),
        verdict="agrees",
        note="The chapter reports (after Ambrosi and Guana) that passive layers make homeostasis reachable "
        "under prescribed load. The reason: the load is shared, so when the active layer grows it "
        "unloads itself (T_a falls with g at fixed σ̄), as under displacement control. Checked here for "
        "the Cauchy law; the public material point also runs the Eshelby law with a passive layer (a "
        "test shows convergence for k_E < 0).",
        parameters=(
            Parameter.of(load_bar),
            Parameter(sigma_star, meaning="homeostatic stress t* (any real)"),
            Parameter(phi_p, 0, 1, meaning="active area fraction 0 < phi < 1"),
            Parameter(mu, 0, _INF, meaning="active modulus mu > 0"),
            Parameter.of(mu_p),
        ),
        checks=(
            _check(
                "SciPy ODE integration of the active layer's ġ = k(T_a − t*)g with λ from the load "
                "balance by brentq at "
                "every step (complex-step stresses), to late times",
                _run_layers,
                {
                    "sigma_bar_over_mu": (-0.5, 1.5),
                    "sigma_star_over_mu": (-0.5, 1.0),
                    "phi": (0.2, 0.8),
                    "mu": (0.3, 3.0),
                    "mu_p": (0.3, 3.0),
                    "k": (0.3, 2.0),
                },
                tolerance=1e-8,
                # the nine branches: each root (active, passive) hyperbolic, Cardano or trigonometric
                extra=tuple(
                    {
                        "sigma_bar_over_mu": (0.5 * active + 0.5 * passive * 1.2),
                        "sigma_star_over_mu": active,
                        "phi": 0.5,
                        "mu": 1.0,
                        "mu_p": 1.2,
                        "k": 1.0,
                    }
                    for active in (-1.4, 0.5, 2.5)
                    for passive in (-1.3, 0.4, 2.6)
                ),
                draws=0,  # the nine samples above already span the space; hypothesis draws more in the tests
            ),
        ),
    )
