"""The reduced dissipation inequality of a growing body (§1.3.5): (1.61), the Mandel stress
(1.61a), the isothermal inequality (1.62), the simple growth law (1.63) and the sign analysis after
(1.64), read from the Coleman–Noll restrictions of :mod:`.coleman_noll`.

The independent checks evaluate a material that obeys (1.60) exactly (a compressible neo-Hookean
solid with thermal terms, random constants) at 30 digits with mpmath, its stress by a complex-step
gradient of the energy, never by the reduced forms themselves.

Findings: the printed (1.61) has the heat-conduction term with a plus sign, + J_A q·∇θ/θ, where
(1.57) and (1.60) give − J_A q·∇θ/θ (an erratum; (1.62) drops the term, so nothing downstream is
affected). The Mandel stress equals the Cauchy stress exactly when J_A = 1 and A commutes with T
(or T = 0), which holds in the chapter's diagonal incompressible case.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from ..._checks import Slack
from ..._checks import sampled_check as _check
from ..._derivation import Derivation, Step, chapter, definition
from ..._derivation import unevaluated_eq as _eq
from ..._numeric import Parameter
from ...symbols import (  # defined once there
    _MANDEL_MINUS_T,
    _T_DISSIPATION,
    J_A,
    A_entries,
    G_dot_mat,
    G_mat,
    L_entries,
    M_entries,
    Psi_g,
    Psi_theta,
    PsiA_entries,
    T_entries,
    T_mat,
    T_star_mat,
    dissipation,
    eta,
    eta_bar,
    left_56,
    principal_stresses,
    q_grad_theta,
    rho_r,
    shown,
    target_stresses,
    theta,
)
from ...symbols import M_mat as _MR_M  # the Mandel stress
from ...symbols import P_mat as _P_M  # the Piola stress of the grown configuration
from ._process import _names, _Process
from .clausius_duhem import _double_dot
from .coleman_noll import (  # the procedure's matrices, steps and checks
    _A,
    _HEAT_PARAMETERS,
    _L,
    _LEFT_56,
    _M,
    _PIOLA,
    _RIGHT_57,
    _T,
    _A_inv,
    _entry_parameters,
    _process_check,
    _PsiA,
)

__all__: list[str] = []

_INF = math.inf


# ======================================================================= (1.61), the Mandel stress, (1.62)
_RIGHT_61 = _double_dot(_M, _L) - J_A * q_grad_theta / theta + J_A * eta_bar
_RIGHT_61_PRINTED = _double_dot(_M, _L) + J_A * q_grad_theta / theta + J_A * eta_bar


def _coleman_noll_state(p: Mapping[str, float], isothermal: bool) -> tuple[dict[str, Any], Any]:
    """An admissible state of a material that obeys (1.60) exactly (no viscosity): the values the
    reduced inequality takes, and the material's dissipation."""
    process = _Process(p)
    dissipation_ = process.make_admissible(viscous=False, isothermal=isothermal)
    grad_A = process.partials()[0]
    mandel = process.A.T * (process.rho_r * grad_A)  # M_r = Aᵀ P_r, P_r = ρ_r ∂Ψ/∂A
    values = _names(M_entries, mandel) | _names(L_entries, process.growth_gradient())
    values |= {"J_A": mpmath.det(process.A), "eta_bar": process.eta_bar}
    if not isothermal:
        values |= {"q_grad_theta": process.q_grad(), "theta": process.theta}
    return values, dissipation_


def _run_61(d: Derivation, p: Mapping[str, float]) -> Slack:
    values, dissipation_ = _coleman_noll_state(p, isothermal=False)
    return Slack(d.slack(mpmath.mpf(0), d.twin.mp(**values)), dissipation_)


@chapter.register("1.61")
def reduced_inequality() -> Derivation:
    """With (1.60), (1.57) reduces to 0 ≤ M_r : Ġ G⁻¹ − J_A q·∇θ/θ + J_A η̄ (1.61)."""
    return Derivation(
        title="The reduced dissipation inequality",
        section="1.3.5",
        assumptions=("(1.57) with (1.60): the left side Λ vanishes; ρ_r = 1; M_r := Aᵀ P_r (1.61a).",),
        steps=(
            _PIOLA,
            Step(
                _eq(rho_r * _PsiA, sp.Matrix(_P_M)),
                "(1.60): P_r = ρ_r ∂Ψ/∂A",
                display=r"\rho_r\frac{\partial\Psi}{\partial\mathbf{A}} = \mathbf{P}_r",
                premise=True,
            ),
            Step(
                _eq(sp.Matrix(Psi_g), sp.zeros(3, 1)),
                "(1.60): ∂Ψ/∂∇θ = 0",
                display=r"\frac{\partial\Psi}{\partial\nabla\theta} = \mathbf{0}",
                premise=True,
            ),
            Step(
                _eq(left_56, 0),
                "(1.60) in Λ (1.56): η = −∂Ψ/∂θ and ∂Ψ/∂∇θ = 0 remove the θ̇ and ∇θ̇ terms, ρ_r ∂Ψ/∂A = "
                "J_A T A⁻ᵀ the Ȧ terms: Λ = 0",
                using=(
                    (left_56, _LEFT_56),
                    (eta, -Psi_theta),
                    *zip(Psi_g, (sp.S.Zero,) * 3, strict=True),
                    *zip(PsiA_entries, sp.Matrix(_P_M) / rho_r, strict=True),
                    (_P_M, J_A * _T * _A_inv.T),
                ),
                by=(3, 1, 2, "1.60", "1.56"),
            ),
            Step(
                sp.LessThan(0, _RIGHT_57),
                "so (1.57) with Λ = 0",
                display=(
                    r"0 \le J_A\,\bar\eta - J_A\,\frac{\mathbf{q}\cdot\nabla\theta}{\theta} + J_A\,"
                    r"\mathbf{A}^{\mathsf{T}}\mathbf{T}\mathbf{A}^{-\mathsf{T}}:\mathbf{L}_G"
                ),
                using=((left_56, sp.S.Zero),),
                by=("1.57", 4),
            ),
            Step(
                _eq(_MR_M, sp.ImmutableMatrix(_A.T) * _P_M),
                "the Mandel stress M_r := Aᵀ P_r (1.61a)",
                display=r"\mathbf{M}_r = \mathbf{A}^{\mathsf{T}}\mathbf{P}_r",
                premise=True,
            ),
            Step(
                _eq(_M, sp.Matrix(_MR_M)),
                "M_ij: the entries of M_r",
                display=r"\mathbf{M}_r = (M_{ij})",
                premise=True,
            ),
            Step(
                _eq(_double_dot(_M, _L), _double_dot(_A.T * J_A * _T * _A_inv.T, _L)),
                "the growth term: M_r : Ġ G⁻¹ = Aᵀ J_A T A⁻ᵀ : Ġ G⁻¹",
                display=(
                    r"\mathbf{M}_r : \dot{\mathbf{G}}\mathbf{G}^{-1} = \mathbf{A}^{\mathsf{T}} J_A"
                    r"\mathbf{T}\mathbf{A}^{-\mathsf{T}} : \dot{\mathbf{G}}\mathbf{G}^{-1}"
                ),
                using=(
                    *zip(M_entries, sp.Matrix(_MR_M), strict=True),
                    (_MR_M, sp.ImmutableMatrix(_A.T) * _P_M),
                    (_P_M, J_A * _T * _A_inv.T),
                ),
                by=(1, 6, 7),
            ),
            Step(
                sp.LessThan(0, _RIGHT_61),
                "so the right side of (1.57), with the growth term in M_r, is >= 0",
                using=((_double_dot(_M, _L), _double_dot(_A.T * J_A * _T * _A_inv.T, _L)),),
                by=(8, 5),
            ),
        ),
        result=sp.LessThan(0, _RIGHT_61),
        printed=sp.LessThan(0, _RIGHT_61_PRINTED),
        display=sp.LessThan(
            0,
            shown(
                "right_61",
                r"\mathbf{M}_r : \dot{\mathbf{G}}\mathbf{G}^{-1}"
                r" - \frac{J_A}{\theta}\,\mathbf{q}\cdot\nabla\theta + J_A\bar{\eta}",
                "M_r : Ġ G⁻¹ − J_A q·∇θ/θ + J_A η̄",
            ),
        ),
        verdict="erratum",
        note="The printed (1.61) has + J_A q·∇θ/θ. From (1.57), whose heat term is printed − J_A q·∇θ/θ, "
        "and Λ = 0 the term keeps its minus: 0 ≤ M_r : Ġ G⁻¹ − (J_A/θ) q·∇θ + J_A η̄. The minus is "
        "the physical sign: Fourier's q = −k∇θ makes −q·∇θ/θ = k|∇θ|²/θ ≥ 0, a dissipation. Why an "
        "erratum and not extraction damage: the plus is printed explicitly, and the extraction keeps "
        "the minus of (1.57). (1.62) assumes ∇θ = 0, so the error does not propagate.",
        parameters=(
            *_entry_parameters(M_entries, L_entries),
            Parameter.of(J_A),
            *_HEAT_PARAMETERS,
        ),
        checks=(
            _process_check(
                "mpmath: admissible states of a material obeying (1.60) (T, η from Ψ, Fourier's q = −k∇θ, "
                "Ġ G⁻¹ = c M_r, η̄ > 0), M_r = Aᵀ ρ_r ∂Ψ/∂A by mpmath.diff: the record's slack against the "
                "material's dissipation",
                _run_61,
            ),
        ),
    )


def _run_mandel(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    from ..growth._point import _complex_step_gradient

    rng = np.random.default_rng(int(1e6 * p["seed"]))
    shear, bulk = rng.uniform(0.3, 3.0, 2)
    A = np.eye(3) * p["scale"] + 0.3 * rng.standard_normal((3, 3))
    if np.linalg.det(A) < 0:
        A[0] *= -1

    def energy(M: np.ndarray) -> Any:  # compressible neo-Hookean, for a matrix or a stack
        log_j = np.log(np.linalg.det(M))
        return shear / 2 * (np.einsum("...ij,...ij->...", M, M) - 3) - shear * log_j + bulk / 2 * log_j**2

    P_r = _complex_step_gradient(energy, A)  # ∂Ψ/∂A, ρ_r = 1
    J_A_ = np.linalg.det(A)
    B = A @ A.T
    T = shear / J_A_ * (B - np.eye(3)) + bulk * np.log(J_A_) / J_A_ * np.eye(3)  # the spatial formula
    values = {s.name: float(v) for s, v in zip(T_entries, T.ravel(), strict=True)}
    values |= {s.name: float(v) for s, v in zip(A_entries, A.ravel(), strict=True)}
    return d.twin(J_A=J_A_, **values), A.T @ P_r - T


@chapter.register("1.61a")
def mandel_stress() -> Derivation:
    """The Mandel stress M_r = Aᵀ P_r = J_A Aᵀ T A⁻ᵀ; M_r − T = (J_A Aᵀ T − T Aᵀ) A⁻ᵀ (1.61a)."""
    difference = (J_A * _A.T * _T - _T * _A.T) * _A_inv.T
    P_r = _P_M
    return Derivation(
        title="The Mandel stress, and exactly when it is the Cauchy stress",
        section="1.3.5",
        assumptions=("M_r := Aᵀ P_r (1.61) with P_r = J_A T A⁻ᵀ (1.60); T symmetric (1.42).",),
        steps=(
            _PIOLA,
            Step(
                _eq(_MANDEL_MINUS_T, sp.ImmutableMatrix(_A.T) * P_r - _T),
                "the Mandel stress M_r := Aᵀ P_r (1.61), less T",
                display=r"\mathbf{M}_r - \mathbf{T} = \mathbf{A}^{\mathsf{T}}\mathbf{P}_r - \mathbf{T}",
                premise=True,
            ),
            Step(
                _eq(_MANDEL_MINUS_T, difference),
                "M_r − T = J_A Aᵀ T A⁻ᵀ − T Aᵀ A⁻ᵀ",
                using=((P_r, J_A * _T * _A_inv.T),),
                by=(2, 1),
            ),
        ),
        result=_eq(_MANDEL_MINUS_T, difference),
        printed=_eq(_MANDEL_MINUS_T, difference),
        display=sp.Eq(
            shown("mandel_minus_T", r"\mathbf{M}_r - \mathbf{T}", "M_r − T"),
            shown(
                "mandel_61a",
                r"\big(J_A \mathbf{A}^{\mathsf{T}}\mathbf{T} - \mathbf{T}\mathbf{A}^{\mathsf{T}}\big)"
                r"\mathbf{A}^{-\mathsf{T}}",
                "(J_A Aᵀ T − T Aᵀ) A⁻ᵀ",
            ),
        ),
        verdict="agrees",
        note="Exactly when M_r = T: T = 0, or J_A = 1 and A commutes with T. Cases: diagonal A and T "
        "with J_A = 1 (the chapter's case before (1.64), true); A = V symmetric (no rotation) with an "
        "isotropic material, J_A = 1 (true: T is a function of B = V²); A = VR with a rotation R that "
        "does not commute with T (false: M_r = Rᵀ T R for isotropic materials); J_A ≠ 1 (false: M_r "
        "= J_A T for diagonal A). M_r is in general not symmetric. The chapter states the diagonal "
        "case only.",
        parameters=(*_entry_parameters(T_entries, A_entries), Parameter.of(J_A)),
        checks=(
            _check(
                "numpy: P_r = ∂Ψ/∂A by complex steps of a compressible neo-Hookean Ψ(A) at a random A; T "
                "by the spatial formula µ/J (B − 1) + λ ln J/J 1; Aᵀ P_r − T against the result",
                _run_mandel,
                {"seed": (0.0, 1.0), "scale": (0.7, 1.5)},
                tolerance=1e-9,
            ),
        ),
    )


def _run_62(d: Derivation, p: Mapping[str, float]) -> Slack:
    values, dissipation_ = _coleman_noll_state(p, isothermal=True)
    return Slack(d.slack(mpmath.mpf(0), d.twin.mp(**values)), dissipation_)


@chapter.register("1.62")
def isothermal_inequality() -> Derivation:
    """Homogeneous temperature: M_r : Ġ G⁻¹ + J_A η̄ >= 0 (1.62)."""
    return Derivation(
        title="The dissipation inequality of growth at uniform temperature",
        section="1.3.5",
        assumptions=("(1.61) with ∇θ = 0.",),
        steps=(
            Step(_eq(q_grad_theta, 0), "a uniform temperature: ∇θ = 0, so q·∇θ = 0", premise=True),
            Step(
                sp.LessThan(0, _double_dot(_M, _L) + J_A * eta_bar),
                "so (1.61) without its heat-conduction term (whatever its sign)",
                using=((q_grad_theta, sp.S.Zero),),
                by=("1.61", 1),
            ),
        ),
        result=sp.LessThan(0, _double_dot(_M, _L) + J_A * eta_bar),
        printed=sp.LessThan(0, _double_dot(_M, _L) + J_A * eta_bar),
        display=sp.LessThan(0, dissipation),
        verdict="agrees",
        note="Agrees; the extraction drops the bar of η̄. Growth must dissipate: M_r : Ġ G⁻¹ >= −J_A η̄.",
        parameters=(
            *_entry_parameters(M_entries, L_entries),
            Parameter.of(J_A),
            Parameter.of(eta_bar),
        ),
        checks=(
            _process_check(
                "mpmath: as for (1.61), at uniform temperature (∇θ = 0)",
                _run_62,
            ),
        ),
    )


@chapter.register("1.63")
def simple_growth_law() -> Derivation:
    """The simple growth law Ġ = (T − T*) G (1.63)."""
    Gd, G, T, Ts = G_dot_mat, G_mat, T_mat, T_star_mat
    relation = _eq(Gd, (T - Ts) * G)
    return definition(
        "A simple stress-driven growth law",
        "1.3.5",
        relation,
        "the illustration of §1.3.5",
        note="Its dissipation is (1.64); its sign analysis (1.64a).",
        assumptions=("(1.50) with K = 1.",),
    )


def _run_sign(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    from ..growth._point import _complex_step_gradient, _neo_energy

    rng = np.random.default_rng(int(1e6 * p["seed"]))
    s1, s2 = rng.uniform(0.6, 1.6, 2)
    A = np.diag([s1, s2, 1 / (s1 * s2)])
    pressure = rng.uniform(-2, 2)
    P_r = _complex_step_gradient(_neo_energy(p["mu"]), A) - pressure * np.linalg.inv(A).T
    T = P_r @ A.T  # (1.48)
    T_star = np.diag(rng.uniform(-2, 2, 3))
    G = np.diag(rng.uniform(0.5, 2.0, 3))
    G_dot = (T - T_star) @ G  # (1.63)
    reference = float(np.sum((A.T @ P_r) * (G_dot @ np.linalg.inv(G))))  # M_r : Ġ G⁻¹, η̄ = 0
    values = {s.name: T[i, i] for i, s in enumerate(principal_stresses)}
    values |= {s.name: T_star[i, i] for i, s in enumerate(target_stresses)}
    return d.twin(**values), reference


@chapter.register("1.64a")
def dissipation_sign() -> Derivation:
    """T : (T − T*) = |T − T*/2|² − |T*|²/4: negative exactly inside a ball, where η̄ > 0 is needed (1.64a)."""
    t_i, s_i = principal_stresses, target_stresses
    ball = sum((x - y / 2) ** 2 for x, y in zip(t_i, s_i, strict=True)) - sum(y**2 for y in s_i) / 4
    return Derivation(
        title="Where the growth law (1.63) needs an entropy source",
        section="1.3.5",
        assumptions=("(1.64) corrected: M_r : Ġ G⁻¹ = T : (T − T*), diagonal, J_A = 1.",),
        steps=(
            Step(
                _eq(_T_DISSIPATION, dissipation - eta_bar),
                "T : (T − T*) = M_r : Ġ G⁻¹, the dissipation D_G of (1.64) less the source J_A η̄ (J_A = 1)",
                premise=True,
            ),
            Step(
                _eq(sum(x * (x - y) for x, y in zip(t_i, s_i, strict=True)), ball),
                "complete the square",
                op="identity",
            ),
            Step(
                sp.Eq(_T_DISSIPATION, ball),
                "so T : (T − T*) is the square of the distance to T*/2, less |T*|²/4",
                using=(
                    (_T_DISSIPATION, dissipation - eta_bar),
                    (
                        dissipation,
                        sum(x**2 for x in t_i) - sum(x * y for x, y in zip(t_i, s_i, strict=True)) + eta_bar,
                    ),
                    (ball, sum(x * (x - y) for x, y in zip(t_i, s_i, strict=True))),
                ),
                by=(1, "1.64", 2),
            ),
        ),
        result=sp.Eq(_T_DISSIPATION, ball),
        printed=sp.Eq(_T_DISSIPATION, ball),
        # the completed square cancels where |T*| ≫ |T|: the twin sums tᵢ (tᵢ − tᵢ*) instead
        numerics=((sp.true, sum(x * (x - y) for x, y in zip(t_i, s_i, strict=True))),),
        verdict="agrees",
        note="The chapter's reading survives the erratum of (1.64): the dissipation of Ġ = (T − T*) G "
        "without a source is negative exactly when T lies inside the ball of radius |T*|/2 centred at "
        "T*/2 (between the stress-free state and the target), so there η̄ > −T : (T − T*) > 0 is "
        "required; Ġ = T G alone dissipates T : T >= 0. The extraction's plus sign would instead make "
        "the sum negative only where T and T* are anti-aligned: the sign decides where.",
        parameters=(
            *(Parameter(s, meaning=f"principal stress {s.name} (any real)") for s in t_i),
            *(Parameter(s, meaning=f"target stress {s.name} (any real)") for s in s_i),
        ),
        checks=(
            _check(
                "numpy: T from (1.48) by complex-step ∂W/∂A at a random diagonal incompressible A and "
                "pressure, Ġ from (1.63), then M_r : Ġ G⁻¹ with M_r = Aᵀ P_r",
                _run_sign,
                {"seed": (0.0, 1.0), "mu": (0.3, 3.0)},
                tolerance=1e-12,
            ),
        ),
    )
