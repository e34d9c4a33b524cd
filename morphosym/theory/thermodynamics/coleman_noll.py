"""The Coleman–Noll procedure for a growing body (§1.3.5): (1.52)–(1.54) and (1.56)–(1.60);
the reduced inequality that follows from it, the Mandel stress and (1.62)–(1.64a) are in
:mod:`.reduced`.

The symbolic side works on the entries of general 3×3 matrices (A, Ȧ, T, Ġ G⁻¹ and ∂Ψ/∂A), so that
nothing assumes symmetry or diagonality unless the chapter does. The independent checks use a
concrete thermoelastic free energy (a compressible neo-Hookean solid with thermal terms, random
constants), evaluate it along the chapter's own process (1.58) at 30 digits with mpmath, and take
every rate as a derivative in time along that process (``mpmath.diff``), every partial derivative
separately: the chain rule and the regrouping are never used to build a reference.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from ..._checks import Check, Slack
from ..._checks import sampled_check as _check
from ..._derivation import Derivation, Step, chapter, definition, same_relation
from ..._derivation import unevaluated_eq as _eq
from ..._numeric import Parameter, lambdified
from ...symbols import (  # defined once there
    J_A,
    J_G,
    A_dot_entries,
    A_entries,
    J,
    L_entries,
    M_entries,
    Psi_g,
    Psi_theta,
    PsiA_entries,
    T_entries,
    _grad_rate_1,
    _t0,
    _tt,
    _under,
    eta,
    eta_bar,
    left_56,
    psi_dot,
    q_grad_theta,
    rho_mass,
    rho_r,
    shown,
    stress_power,
    stress_power_J,
    theta,
    theta_dot,
)
from ...symbols import P_mat as _P_M  # the Piola stress of the grown configuration
from ...symbols import X0_coords as _X0
from ...symbols import X_coords as _X
from ...symbols import grad_theta_dot as grad_rate  # ∇θ̇
from ...symbols import grad_theta_dot_under as _gd_u
from ...symbols import grad_theta_under as _g_u
from ._process import _PROCESS_SPACE, _ddot, _names, _Process
from .clausius_duhem import _double_dot

__all__: list[str] = []

_INF = math.inf

_A = sp.Matrix(3, 3, A_entries)
_Ad = sp.Matrix(3, 3, A_dot_entries)
_T = sp.Matrix(3, 3, T_entries)
_L = sp.Matrix(3, 3, L_entries)
_PsiA = sp.Matrix(3, 3, PsiA_entries)
_M = sp.Matrix(3, 3, M_entries)
_A_inv = _A.adjugate() / _A.det()
#: (1.60), the Piola stress, a premise of (1.61) and (1.61a)
_PIOLA = Step(
    _eq(_P_M, J_A * _T * _A_inv.T),
    "(1.60): the Piola stress P_r = J_A T A⁻ᵀ",
    display=r"\mathbf{P}_r = J_A\mathbf{T}\mathbf{A}^{-\mathsf{T}}",
    premise=True,
)
#: the parameters of the heat and entropy terms of the dissipation inequalities
_HEAT_PARAMETERS = (Parameter.of(q_grad_theta), Parameter.of(theta), Parameter.of(eta_bar))


def _process_check(
    method: str, run: Callable[[Derivation, Mapping[str, float]], Any], tolerance: float = 1e-20
) -> Check:
    """A 30-digit check of a record along the process (1.58), sampled from its space."""
    return _check(method, run, _PROCESS_SPACE, tolerance=tolerance, precision="mpmath")


def _entry_parameters(*groups: tuple[sp.Symbol, ...]) -> tuple[Parameter, ...]:
    return tuple(Parameter.of(s) for group in groups for s in group)


# ======================================================================= (1.52)–(1.54)
@chapter.register("1.52")
def constitutive_assumptions() -> Derivation:
    """The constitutive relations Ψ̂, η̂, T̂, q̂ of (A, θ, ∇θ) to be restricted (1.52)."""
    A, g = sp.Symbol("A"), sp.Symbol("grad_theta")
    names = ("Psi", "eta", "T", "q")
    relation = _eq(
        sp.Matrix([sp.Symbol(n) for n in names]),
        sp.Matrix([sp.Function(n + "_hat")(A, theta, g) for n in names]),
    )
    return definition(
        "Constitutive relations and their arguments",
        "1.3.5",
        relation,
        "the constitutive assumptions of rational thermodynamics",
        note="Stated. (1.60) shows that Ψ̂ cannot depend on ∇θ.",
        assumptions=("Truesdell's equipresence: all four depend on the same arguments A, θ, ∇θ.",),
    )


def _run_pulled_back(d: Derivation, p: Mapping[str, float]) -> Slack:
    process = _Process(p)
    dissipation_ = process.make_admissible(viscous=True)
    J_A_, J_G_ = mpmath.det(process.A), mpmath.det(process.G)
    lhs = d.lhs_twin.mp(J_G=J_G_, rho_r=process.rho_r, psi_dot=process.psi_rate())
    rhs = d.twin.mp(
        J_A=J_A_,
        J_G=J_G_,
        rho_r=process.rho_r,
        P_T=_ddot(process.T, process.velocity_gradient()),
        theta_dot=process.theta_dot,
        eta=process.eta,
        q_grad_theta=process.q_grad(),
        theta=process.theta,
        eta_bar=process.eta_bar,
    )
    return Slack(d.slack(lhs, rhs), J_G_ * dissipation_)


@chapter.register("1.53")
def clausius_duhem_times_J() -> Derivation:
    """The Clausius–Duhem inequality (1.47) times J, per unit initial volume (1.53)."""
    rhs_47 = stress_power - rho_mass * theta_dot * eta - q_grad_theta / theta + eta_bar
    rhs = J_A * J_G * (stress_power - q_grad_theta / theta + eta_bar) - J_G * rho_r * theta_dot * eta
    printed = sp.LessThan(J * rho_mass * psi_dot, J * rhs_47)
    pulled = {J: J_A * J_G, rho_mass: rho_r / J_A}
    return Derivation(
        title="The Clausius-Duhem inequality with the constitutive relations, times J",
        section="1.3.5",
        assumptions=(
            "(1.47) with Ψ̂, η̂, T̂, q̂ of (1.52) inserted; J > 0; J = J_A J_G (1.35a), J_A ρ = ρ_r (1.36).",
        ),
        steps=(
            Step(
                sp.LessThan(J * rho_mass * psi_dot, J * rhs_47),
                "multiply (1.47) by J > 0: the inequality keeps its direction",
                by=("1.47",),
            ),
            Step(
                _eq(J * rho_mass, J_G * rho_r),
                "J ρ = J_A J_G ρ = J_G ρ_r",
                using=tuple(pulled.items()),
                by=("1.35a", "1.36"),
            ),
            Step(
                _eq(J * rhs_47, rhs),
                "the right side per unit initial volume",
                using=tuple(pulled.items()),
                by=("1.35a", "1.36"),
            ),
            Step(
                sp.LessThan(J_G * rho_r * psi_dot, rhs),
                "so (1.47) times J, per unit initial volume",
                using=((J * rho_mass, J_G * rho_r), (J * rhs_47, rhs)),
                by=(2, 3, 1),
            ),
        ),
        result=sp.LessThan(J_G * rho_r * psi_dot, rhs),
        printed=printed,
        verdict="agrees",
        agreement=lambda res, prn: same_relation(res, prn.subs(pulled)),
        note="The extraction drops the dot of Ḟ and the bar of η̄. Jρ = J_G ρ_r is the mass per unit "
        "initial volume: it grows with J_G, and is what (1.56) divides by.",
        parameters=(
            Parameter.of(J_A),
            Parameter.of(J_G),
            Parameter.of(rho_r),
            Parameter.of(stress_power),
            Parameter.of(theta_dot),
            Parameter.of(eta),
            *_HEAT_PARAMETERS,
        ),
        checks=(
            _process_check(
                "mpmath: admissible states of a growing thermo-viscoelastic material (Coleman-Noll stress "
                "plus 2ν sym(Ȧ A⁻¹), Fourier's q = −k∇θ, Ġ G⁻¹ = c M_r, η̄ > 0) along the process (1.58), "
                "ψ̇ and Ḟ by mpmath.diff: the record's slack against J_G times the material's dissipation",
                _run_pulled_back,
            ),
        ),
    )


def _run_chain_rule(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    process = _Process(p, gradient_energy=True)
    grad_A, grad_theta, grad_g = process.partials()
    values = _names(PsiA_entries, grad_A) | _names(A_dot_entries, process.A_dot)
    values |= {s.name: v for s, v in zip(Psi_g, grad_g, strict=True)}
    values |= {s.name: v for s, v in zip(grad_rate, process.g_dot, strict=True)}
    closed = d.twin.mp(Psi_theta=grad_theta, theta_dot=process.theta_dot, **values)
    return closed, process.psi_rate()


@chapter.register("1.54")
def chain_rule() -> Derivation:
    """The chain rule Ψ̇ = ∂Ψ/∂A : Ȧ + ∂Ψ/∂θ θ̇ + ∂Ψ/∂∇θ · ∇θ̇ (1.54)."""
    tt = sp.Symbol("t", real=True)
    args = [sp.Function(f"a{i}")(tt) for i in range(13)]
    composed = sp.Function("Psi")(*args)
    chain = sum(sp.diff(composed, a) * sp.diff(a, tt) for a in args)
    rule = (
        _double_dot(_PsiA, _Ad)
        + Psi_theta * theta_dot
        + sum(x * y for x, y in zip(Psi_g, grad_rate, strict=True))
    )
    return Derivation(
        title="The chain rule for the free energy",
        section="1.3.5",
        assumptions=("Ψ̂(A, θ, ∇θ) differentiable; A, θ, ∇θ along a process in time.",),
        steps=(
            Step(
                _eq(sp.Derivative(composed, tt), chain),
                "the chain rule for a function of 13 arguments (9 entries of A, θ, 3 of ∇θ)",
                display=(
                    r"\frac{d}{dt}\Psi\big(a_1(t), \dots, a_{13}(t)\big) = \sum_{k=1}^{13} \frac{"
                    r"\partial\Psi}{\partial a_k}\,\dot{a}_k"
                ),
                op="identity",
            ),
            Step(
                _eq(psi_dot, sp.Derivative(composed, tt)),
                "ψ̇: the rate of Ψ̂(A, θ, ∇θ) along a process, its arguments a_k(t) the entries of A, then θ, "
                "then ∇θ",
                display=r"\dot{\psi} = \frac{d}{dt}\Psi\big(a_1(t), \dots, a_{13}(t)\big)",
                premise=True,
            ),
            Step(
                _eq(chain, rule),
                "in the chapter's notation, the arguments a_k the entries of A, then θ, then ∇θ: ∂Ψ/∂A_ij, "
                "∂Ψ/∂θ, ∂Ψ/∂(∇θ)_i and the rates Ȧ_ij, θ̇, (∇θ̇)_i",
                display=(
                    r"\sum_{k=1}^{13} \frac{\partial\Psi}{\partial a_k}\,\dot{a}_k = \frac{\partial\Psi}{"
                    r"\partial\mathbf{A}} : \dot{\mathbf{A}} + \frac{\partial\Psi}{\partial\theta}"
                    r"\,\dot{\theta} + \frac{\partial\Psi}{\partial\nabla\theta}\cdot\nabla\dot{\theta}"
                ),
                premise=True,
            ),
            Step(
                sp.Eq(psi_dot, rule),
                "so the chain rule in the rates of A, θ and ∇θ",
                using=(
                    (psi_dot, sp.Derivative(composed, tt)),
                    (sp.Derivative(composed, tt), chain),
                    (chain, rule),
                ),
                by=(3, 1, 2),
            ),
        ),
        result=sp.Eq(psi_dot, rule),
        printed=sp.Eq(psi_dot, rule),
        verdict="agrees",
        note="The extraction loses the dot of the last factor (∇θ̇) and writes ':' before θ̇, a scalar.",
        parameters=(
            *_entry_parameters(PsiA_entries, A_dot_entries),
            Parameter.of(Psi_theta),
            Parameter.of(theta_dot),
            *_entry_parameters(Psi_g, grad_rate),
        ),
        checks=(
            _process_check(
                "mpmath (30 digits): d/dt Ψ along the process (1.58) through a random state, against the "
                "13 partial derivatives of a thermoelastic Ψ, each by its own mpmath.diff",
                _run_chain_rule,
            ),
        ),
    )


# ======================================================================= (1.56), (1.57)
_LEFT_56 = (
    _double_dot(rho_r * _PsiA - J_A * _T * _A_inv.T, _Ad)
    + rho_r * (Psi_theta + eta) * theta_dot
    + rho_r * sum(x * y for x, y in zip(Psi_g, grad_rate, strict=True))
)
_RIGHT_57 = _double_dot(_A.T * J_A * _T * _A_inv.T, _L) - J_A * q_grad_theta / theta + J_A * eta_bar


#: Λ: the terms of (1.53)/J_G in the rates, with the elastic part J_A T A⁻ᵀ : Ȧ of the stress power (1.55)
_LAMBDA = rho_r * psi_dot - _double_dot(J_A * _T * _A_inv.T, _Ad) + rho_r * eta * theta_dot


def _lambda_step() -> Step:
    """The definition of Λ (a premise)."""
    return Step(
        _eq(left_56, _LAMBDA),
        "Λ := ρ_r ψ̇ − J_A T A⁻ᵀ : Ȧ + ρ_r η θ̇: the terms of (1.53)/J_G in the rates Ȧ, θ̇, ∇θ̇ (the "
        "elastic part of the stress power (1.55))",
        display=(
            r"\Lambda := \rho_r\dot{\psi} - J_A\mathbf{T}\mathbf{A}^{-\mathsf{T}} : \dot{"
            r"\mathbf{A}} + \rho_r\eta\dot{\theta}"
        ),
        premise=True,
    )


def _run_left_56(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    process = _Process(p, gradient_energy=True)
    grad_A, grad_theta, grad_g = process.partials()
    J_A_ = mpmath.det(process.A)
    A_inv = process.A**-1
    # ρ_r ψ̇ − (J_A T : Ḟ F⁻¹ − J_A Aᵀ T A⁻ᵀ : Ġ G⁻¹) + ρ_r η θ̇, every rate along the process
    elastic_power = J_A_ * (
        _ddot(process.T, process.velocity_gradient())
        - _ddot(process.A.T * process.T * A_inv.T, process.growth_gradient())
    )
    reference = (
        process.rho_r * process.psi_rate() - elastic_power + process.rho_r * process.eta * process.theta_dot
    )
    values = _names(PsiA_entries, grad_A) | _names(A_dot_entries, process.A_dot)
    values |= _names(T_entries, process.T) | _names(A_entries, process.A)
    values |= {s.name: v for s, v in zip(Psi_g, grad_g, strict=True)}
    values |= {s.name: v for s, v in zip(grad_rate, process.g_dot, strict=True)}
    closed = d.twin.mp(
        Psi_theta=grad_theta,
        theta_dot=process.theta_dot,
        rho_r=process.rho_r,
        J_A=J_A_,
        eta=process.eta,
        **values,
    )
    return closed, reference


def _process_parameters() -> tuple[Parameter, ...]:
    return (
        *_entry_parameters(PsiA_entries, A_dot_entries, T_entries, A_entries),
        Parameter.of(Psi_theta),
        Parameter.of(theta_dot),
        *_entry_parameters(Psi_g, grad_rate),
        Parameter.of(rho_r),
        Parameter.of(J_A),
        Parameter.of(eta),
    )


@chapter.register("1.56")
def regrouped_left() -> Derivation:
    """The terms of (1.53)/J_G in Ȧ, θ̇ and ∇θ̇, collected: the left side of (1.56)."""
    rule = (
        _double_dot(_PsiA, _Ad)
        + Psi_theta * theta_dot
        + sum(x * y for x, y in zip(Psi_g, grad_rate, strict=True))
    )
    return Derivation(
        title="Coleman-Noll: the terms in the rates Ȧ, θ̇, ∇θ̇",
        section="1.3.5",
        assumptions=(
            "(1.53) divided by J_G > 0, with (1.54) for ψ̇ and the elastic part J_A T A⁻ᵀ : Ȧ of (1.55).",
        ),
        steps=(
            _lambda_step(),
            Step(
                sp.Eq(left_56, _LEFT_56),
                "with ψ̇ from the chain rule (1.54), regrouped by rate",
                display=(
                    r"\begin{aligned}\Lambda &= \Big(\rho_r\frac{\partial\Psi}{\partial"
                    r"\mathbf{A}} - J_A\mathbf{T}\mathbf{A}^{-\mathsf{T}}\Big) : \dot{\mathbf{A}} + \rho_r"
                    r"\Big(\frac{\partial\Psi}{\partial\theta} + \eta\Big)\dot{\theta} + \rho_r\frac{\partial"
                    r"\Psi}{\partial\nabla\theta}\cdot\nabla\dot{\theta}\end{aligned}"
                ),
                using=((left_56, _LAMBDA), (psi_dot, rule)),
                by=(1, "1.54"),
            ),
        ),
        result=sp.Eq(left_56, _LEFT_56),
        printed=sp.Eq(left_56, _LEFT_56),
        display=sp.Eq(
            left_56,
            shown(
                "left_56",
                r"\Big(\rho_r \frac{\partial\Psi}{\partial\mathbf{A}}"
                r" - J_A\mathbf{T}\mathbf{A}^{-\mathsf{T}}\Big) : \dot{\mathbf{A}}"
                r" + \rho_r\Big(\frac{\partial\Psi}{\partial\theta} + \eta\Big)\dot{\theta}"
                r" + \rho_r \frac{\partial\Psi}{\partial\nabla\theta}\cdot\nabla\dot{\theta}",
                "(ρ_r ∂Ψ/∂A − J_A T A⁻ᵀ) : Ȧ + ρ_r(∂Ψ/∂θ + η) θ̇ + ρ_r ∂Ψ/∂∇θ · ∇θ̇",
            ),
        ),
        verdict="agrees",
        note="(1.56) and (1.57) are one inequality printed over two lines: Λ ≤ right side of (1.57). "
        "Written out in the entries of general A, T (not symmetric, not diagonal). The extraction drops "
        "the dot of ∇θ̇.",
        parameters=_process_parameters(),
        checks=(
            _process_check(
                "mpmath: ρ_r ψ̇ along the process (1.58) minus J_A (T : Ḟ F⁻¹ − Aᵀ T A⁻ᵀ : Ġ G⁻¹), Ḟ by "
                "mpmath.diff of A(t) G(t), plus ρ_r η θ̇; partials of Ψ each by mpmath.diff",
                _run_left_56,
            ),
        ),
    )


def _left_side(process: _Process) -> Any:
    """Λ from its definition, ρ_r ψ̇ − J_A (T : Ḟ F⁻¹ − Aᵀ T A⁻ᵀ : Ġ G⁻¹) + ρ_r η θ̇, every rate along
    the process (mpmath.diff): the terms of (1.53)/J_G in the rates, without the chain rule."""
    J_A_ = mpmath.det(process.A)
    A_inv = process.A**-1
    elastic_power = J_A_ * (
        _ddot(process.T, process.velocity_gradient())
        - _ddot(process.A.T * process.T * A_inv.T, process.growth_gradient())
    )
    return (
        process.rho_r * process.psi_rate() - elastic_power + process.rho_r * process.eta * process.theta_dot
    )


def _run_inequality_57(d: Derivation, p: Mapping[str, float]) -> Slack:
    process = _Process(p)
    dissipation_ = process.make_admissible(viscous=True)  # viscous: Λ ≠ 0
    lhs = d.lhs_twin.mp(Lambda_56=_left_side(process))
    rhs = d.twin.mp(
        J_A=mpmath.det(process.A),
        q_grad_theta=process.q_grad(),
        theta=process.theta,
        eta_bar=process.eta_bar,
        **_names(T_entries, process.T),
        **_names(A_entries, process.A),
        **_names(L_entries, process.growth_gradient()),
    )
    return Slack(d.slack(lhs, rhs), dissipation_)


@chapter.register("1.57")
def regrouped_inequality() -> Derivation:
    """(1.53)/J_G regrouped: Λ ≤ Aᵀ J_A T A⁻ᵀ : Ġ G⁻¹ − J_A q·∇θ/θ + J_A η̄ (1.57)."""
    power_split = _double_dot(_T * _A_inv.T, _Ad) + _double_dot(_A.T * _T * _A_inv.T, _L)
    return Derivation(
        title="Coleman-Noll: the regrouped inequality",
        section="1.3.5",
        assumptions=("(1.53); J_G > 0; the split (1.55) of the stress power; Λ the left side (1.56).",),
        steps=(
            Step(
                _eq(stress_power_J, J * stress_power),
                "J T : Ḟ F⁻¹ is J times the stress power P_T = T : Ḟ F⁻¹",
                premise=True,
            ),
            Step(
                _eq(stress_power, power_split),
                "(1.55) divided by J: T : Ḟ F⁻¹ = T A⁻ᵀ : Ȧ + Aᵀ T A⁻ᵀ : Ġ G⁻¹",
                display=(
                    r"\mathbf{T} : \dot{\mathbf{F}}\mathbf{F}^{-1} = \mathbf{T}\mathbf{A}^{-"
                    r"\mathsf{T}} : \dot{\mathbf{A}} + \mathbf{A}^{\mathsf{T}}\mathbf{T}\mathbf{A}^{-"
                    r"\mathsf{T}} : \dot{\mathbf{G}}\mathbf{G}^{-1}"
                ),
                using=((stress_power, stress_power_J / J),),
                by=(1, "1.55"),
            ),
            _lambda_step(),
            Step(
                sp.LessThan(left_56, _RIGHT_57),
                "(1.53) divided by J_G > 0, with the split of the stress power: Λ on the left",
                using=((left_56, _LAMBDA), (stress_power, power_split)),
                by=(3, 2, "1.53"),
            ),
        ),
        result=sp.LessThan(left_56, _RIGHT_57),
        printed=sp.LessThan(left_56, _RIGHT_57),
        display=sp.LessThan(
            left_56,
            shown(
                "right_57",
                r"\mathbf{A}^{\mathsf{T}} J_A \mathbf{T}\mathbf{A}^{-\mathsf{T}}"
                r" : \dot{\mathbf{G}}\mathbf{G}^{-1}"
                r" - \frac{J_A}{\theta}\,\mathbf{q}\cdot\nabla\theta + J_A\bar{\eta}",
                "Aᵀ J_A T A⁻ᵀ : Ġ G⁻¹ − J_A q·∇θ/θ + J_A η̄",
            ),
        ),
        verdict="agrees",
        note="In the entries of general matrices. The growth term is the Mandel-type stress Aᵀ J_A T A⁻ᵀ "
        "against Ġ G⁻¹; ρ_r is kept (the chapter then sets ρ_r = 1).",
        parameters=(
            *_entry_parameters(T_entries, A_entries, L_entries),
            Parameter.of(J_A),
            *_HEAT_PARAMETERS,
        ),
        checks=(
            _process_check(
                "mpmath: admissible states of a growing thermo-viscoelastic material (as for (1.53)), Λ from "
                "its definition along the process (ψ̇ and Ḟ by mpmath.diff): the record's slack against the "
                "material's dissipation",
                _run_inequality_57,
            ),
        ),
    )


# ======================================================================= (1.58), (1.59)


def _fields_58() -> tuple[sp.Expr, sp.Expr]:
    A_field = _under["A"] + (_tt - _t0) * _under["A_dot"]
    theta_field = (
        _under["theta"]
        + (_tt - _t0) * _under["theta_dot"]
        + sum((g + (_tt - _t0) * gd) * (x - x0) for g, gd, x, x0 in zip(_g_u, _gd_u, _X, _X0, strict=True))
    )
    return A_field, theta_field


@chapter.register("1.58")
def independent_process() -> Derivation:
    """The process A = A + (t − t0)Ȧ, θ = θ + (t − t0)θ̇ + [∇θ + (t − t0)∇θ̇]·(X − X0) (1.58)."""
    A_field, theta_field = _fields_58()
    relation = _eq(
        sp.Matrix([sp.Function("A")(*_X, _tt), sp.Function("theta")(*_X, _tt)]),
        sp.Matrix([A_field, theta_field]),
    )
    return definition(
        "A process through arbitrary values of A, Ȧ, θ, θ̇, ∇θ, ∇θ̇",
        "1.3.5",
        relation,
        "the chapter's construction (footnote 4)",
        note="A need not be compatible (it is the elastic part, not a gradient). The gradient is with "
        "respect to X.",
        assumptions=(
            "The underlined values are arbitrary constants; each of the nine entries of A is affine in t "
            "(checked with one entry standing for all nine).",
        ),
        display=(
            r"\begin{aligned}"
            r" \mathbf{A}(\mathbf{X}, t) &= \underline{\mathbf{A}}"
            r" + (t - t_0)\,\underline{\dot{\mathbf{A}}}, \\"
            r" \theta(\mathbf{X}, t) &= \underline{\theta} + (t - t_0)\,\underline{\dot{\theta}}"
            r" + \bigl[\underline{\nabla\theta} + (t - t_0)\,\underline{\nabla\dot{\theta}}\bigr]"
            r" \cdot (\mathbf{X} - \mathbf{X}_0)"
            r" \end{aligned}"
        ),
    )


def _run_values_59(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    rng = np.random.default_rng(int(1e6 * p["seed"]))
    values = {
        s: float(v) for s, v in zip((*_under.values(), *_g_u, *_gd_u), rng.uniform(0.2, 2.0, 10), strict=True)
    }
    point = {x0: float(v) for x0, v in zip(_X0, rng.uniform(-1, 1, 3), strict=True)}
    start = float(rng.uniform(-1, 1))
    A_field, theta_field = (
        lambdified((*_X, _tt), f.subs(values).subs(point).subs(_t0, start), "mpmath") for f in _fields_58()
    )
    X0 = [mpmath.mpf(point[x]) for x in _X0]
    t0 = mpmath.mpf(start)
    theta_at = lambda *args: theta_field(*args)  # noqa: E731
    reference = [
        A_field(*X0, t0),
        mpmath.diff(lambda s: A_field(*X0, s), t0),
        theta_at(*X0, t0),
        mpmath.diff(lambda s: theta_at(*X0, s), t0),
        mpmath.diff(lambda x: theta_at(x, X0[1], X0[2], t0), X0[0]),
        mpmath.diff(lambda x, s: theta_at(x, X0[1], X0[2], s), (X0[0], t0), (1, 1)),
    ]
    prescribed = [
        mpmath.mpf(values[key])
        for key in (_under["A"], _under["A_dot"], _under["theta"], _under["theta_dot"], _g_u[0])
    ]
    closed = [*prescribed, d.twin.mp(gd_u1=mpmath.mpf(values[_gd_u[0]]))]
    return closed, reference


#: θ of (1.58), an operator applied and evaluated at (X0, t0), as a display (format op, value)
_THETA_AT = (
    r"{op}\big[\underline{{\theta}} + (t - t_0)\,\underline{{\dot{{\theta}}}}"
    r" + \big(\underline{{\nabla\theta}} + (t - t_0)\,\underline{{\nabla\dot{{\theta}}}}\big)"
    r" \cdot (\mathbf{{X}} - \mathbf{{X}}_0)\big]_{{(\mathbf{{X}}_0,\, t_0)}} = {value}"
)


_A_AT = (
    r"{op}\big[\underline{{\mathbf{{A}}}} + (t - t_0)\,\underline{{\dot{{\mathbf{{A}}}}}}\big]"
    r"_{{(\mathbf{{X}}_0,\, t_0)}} = {value}"
)


@chapter.register("1.59")
def process_values() -> Derivation:
    """At (X0, t0) the process (1.58) takes the prescribed A, Ȧ, θ, θ̇, ∇θ and ∇θ̇ (1.59)."""
    A_field, theta_field = _fields_58()
    at = {_tt: _t0, **dict(zip(_X, _X0, strict=True))}
    A_of, theta_of = (sp.Function(name)(*_X, _tt) for name in ("A", "theta"))  # the fields of (1.58)

    def _there(expr: sp.Basic) -> sp.Basic:  # the field evaluated at (X0, t0), shown unevaluated
        return sp.Subs(expr, tuple(at), tuple(at.values()))

    values = [
        _there(A_of),
        _there(sp.Derivative(A_of, _tt)),
        _there(theta_of),
        _there(sp.Derivative(theta_of, _tt)),
        *(_there(sp.Derivative(theta_of, x)) for x in _X),
        *(_there(sp.Derivative(theta_of, x, _tt)) for x in _X),
    ]
    prescribed = [_under["A"], _under["A_dot"], _under["theta"], _under["theta_dot"], *_g_u, *_gd_u]
    return Derivation(
        title="The process takes the prescribed values: they are independent",
        section="1.3.5",
        assumptions=("The fields (1.58).",),
        steps=(
            Step(
                _eq(_grad_rate_1, values[7]),
                "(∇θ̇)₁: the mixed derivative ∂²θ/∂X1∂t of the process at (X0, t0)",
                display=r"(\nabla\dot{\theta})_1 = \frac{\partial^2\theta}{\partial X_1\,\partial t}"
                r"\Big|_{(\mathbf{X}_0,\, t_0)}",
                premise=True,
            ),
            Step(
                _eq(sp.Matrix(values), sp.Matrix(prescribed)),
                "the fields (1.58) and their derivatives at (X0, t0): A, Ȧ, θ, θ̇, ∇θ and ∇θ̇ are the "
                "prescribed values",
                display=(
                    r"\big(\mathbf{A}, \dot{\mathbf{A}}, \theta, \dot{\theta}, \nabla\theta,"
                    r" \nabla\dot{\theta}\big)\big|_{(\mathbf{X}_0,\, t_0)} = \big(\underline{\mathbf{A}},"
                    r" \underline{\dot{\mathbf{A}}}, \underline{\theta}, \underline{\dot{\theta}},"
                    r" \underline{\nabla\theta}, \underline{\nabla\dot{\theta}}\big)"
                ),
                using=((A_of, A_field), (theta_of, theta_field)),
                by=("1.58",),
            ),
            Step(
                sp.Eq(_grad_rate_1, _gd_u[0]),
                "in particular the mixed derivative ∂²θ/∂X1∂t at (X0, t0)",
                using=tuple(zip(values, prescribed, strict=True)),
                by=(1, 2),
            ),
        ),
        result=sp.Eq(_grad_rate_1, _gd_u[0]),
        printed=sp.Eq(_grad_rate_1, _gd_u[0]),
        verdict="agrees",
        note="All six values are verified symbolically (steps); the result records the least obvious, "
        "∇θ̇ (first component), a mixed derivative.",
        parameters=(Parameter.of(_gd_u[0]),),
        checks=(
            _process_check(
                "mpmath.diff of the fields (1.58) at (X0, t0), random prescribed values (the mixed "
                "∂²θ/∂X∂t for ∇θ̇)",
                _run_values_59,
                tolerance=1e-13,
            ),
        ),
    )


# ======================================================================= (1.60)
def _run_coleman_noll(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    process = _Process(p)
    grad_A, grad_theta, _ = process.partials()
    q_grad = sum(x * y for x, y in zip(process.q, process.g, strict=True))

    def slack(theta_rate: Any = 0, A_rate: mpmath.matrix | None = None) -> Any:
        """The slack of (1.53)/J_G from primitives, for the process with these rates."""
        trial = _Process(p)
        trial.theta_dot = mpmath.mpf(theta_rate)
        trial.A_dot = A_rate if A_rate is not None else mpmath.matrix(3, 3)
        return trial.slack_53_over_JG(trial.T, trial.eta, q_grad, trial.psi_rate())

    base = slack()
    # the η that makes the slack independent of θ̇ (its θ̇-coefficient is −ρ_r(∂Ψ/∂θ + η))
    eta_star = process.eta + (slack(theta_rate=1) - base) / process.rho_r
    # the P_r that makes it independent of Ȧ (coefficient J_A (T A⁻ᵀ)_ij − ρ_r ∂Ψ/∂A_ij)
    J_A_ = mpmath.det(process.A)
    trial_P = J_A_ * process.T * (process.A**-1).T
    P_star = []
    for i in range(3):
        for j in range(3):
            unit = mpmath.matrix(3, 3)
            unit[i, j] = 1
            P_star.append(trial_P[i, j] - (slack(A_rate=unit) - base))
    closed = [d.twin.mp(Psi_theta=grad_theta)] + [process.rho_r * grad_A[i // 3, i % 3] for i in range(9)]
    return closed, [eta_star, *P_star]


@chapter.register("1.60")
def coleman_noll() -> Derivation:
    """Coleman–Noll: P_r = J_A T A⁻ᵀ = ∂Ψ/∂A, η = −∂Ψ/∂θ, ∂Ψ/∂∇θ = 0 (1.60)."""
    coefficient = rho_r * (Psi_theta + eta)  # the θ̇-coefficient of Λ in (1.56)
    return Derivation(
        title="Coleman-Noll: the Piola stress, the entropy and no dependence on ∇θ",
        section="1.3.5",
        assumptions=(
            "(1.56)–(1.57) for every process; by (1.58)–(1.59) Ȧ, θ̇ and ∇θ̇ take arbitrary values at "
            "(X0, t0) while A, θ, ∇θ, Ġ stay fixed; ρ_r = 1 as in the chapter (kept here).",
        ),
        steps=(
            Step(
                sp.Eq(coefficient, 0),
                "Coleman-Noll: (1.57) holds for every process, and by (1.58)–(1.59) θ̇ takes any value "
                "at a fixed state while the right side of (1.57) does not change; Λ of (1.56) is "
                "affine in θ̇, Λ = d + c θ̇, so its coefficient c vanishes (were c ≠ 0, the process "
                "with θ̇ = −(d + 1)/c would break (1.57))",
                display=r"\frac{\partial \Lambda}{\partial \dot{\theta}} = \rho_r"
                r"\Big(\frac{\partial\Psi}{\partial\theta} + \eta\Big) = 0",
                by=("1.57", "1.56"),
                op="arbitrary",
                every=theta_dot,
            ),
            Step(
                _eq(eta, -Psi_theta),
                "solve ρ_r(∂Ψ/∂θ + η) = 0 for η (the Ȧ and ∇θ̇ coefficients give P_r = ∂Ψ/∂A and "
                "∂Ψ/∂∇θ = 0 alike)",
                solves=sp.Eq(coefficient, 0),
                by=(1,),
                op="solve",
            ),
        ),
        result=sp.Eq(eta, -Psi_theta),
        printed=sp.Eq(eta, -Psi_theta),
        verdict="agrees",
        note="All three results are derived; the recorded result is the entropy, and the check also "
        "recovers P_r. The check runs the argument itself: for a thermoelastic Ψ and a trial T, η, it "
        "finds from the primitive slack of (1.53) the η and P_r that make the slack independent of θ̇ "
        "and Ȧ, and compares them with −∂Ψ/∂θ and ∂Ψ/∂A.",
        parameters=(Parameter.of(Psi_theta),),
        checks=(
            _process_check(
                "mpmath: the slack of (1.53)/J_G from primitives along (1.58) at θ̇ = 0, 1 and Ȧ = 0, E_ij; "
                "the η and P_r that cancel the dependence, against −∂Ψ/∂θ and ρ_r ∂Ψ/∂A by mpmath.diff",
                _run_coleman_noll,
            ),
        ),
    )
