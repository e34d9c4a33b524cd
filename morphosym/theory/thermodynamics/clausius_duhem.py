"""The Clausius-Duhem inequality (1.47) in terms of the free energy ψ = ε − θη (§1.3.2); the split of
the stress power for F = AG (1.55) on general matrices, and the dissipation (1.64) of the growth law
(1.63) (§1.3.5).

(1.47) is derived from the local laws (1.44) and (1.46) (themselves derived from the integral
balances in :mod:`morphosym.balance`), symbolically, with the divergence identity θ ∇·(q/θ) = ∇·q −
q·∇θ/θ verified on explicit fields. Its independent check evaluates (1.46) and (1.44) at random
states, with the divergence of q/θ taken by finite differences of random smooth fields, never from
the identity.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from ..._checks import Slack
from ..._checks import sampled_check as _check
from ..._derivation import Derivation, Step, chapter
from ..._derivation import unevaluated_eq as _eq
from ..._numeric import Parameter, lambdified
from ...symbols import (
    J_A,
    A_dot_entries,
    A_entries,
    J,
    L_entries,
    T_entries,
    dissipation,
    div_q,
    div_q_over_theta,
    eps_dot,
    eta,
    eta_bar,
    eta_dot,
    principal_stresses,
    psi_dot,
    q_grad_theta,
    rho_mass,
    shown,
    stress_power,
    stress_power_J,
    target_stresses,
    theta,
    theta_dot,
)
from ...symbols import A_dot_mat as _Ad_M
from ...symbols import A_mat as _A_M
from ...symbols import F_dot_mat as _Fd_M
from ...symbols import F_mat as _F_M
from ...symbols import G_dot_mat as _Gd_M
from ...symbols import G_mat as _G_M
from ...symbols import L_G_mat as _L_M
from ...symbols import M_mat as _MR_M
from ...symbols import P_mat as _P_M
from ...symbols import T_mat as _T_M
from ...symbols import T_star_mat as _Ts_M
from ...symbols import V_mat as _V_M
from ...symbols import X_real as _X_REF
from ...symbols import t_real as _T_TIME
from ..balance import _ENTROPY_SLACK, ENERGY_LOCAL, ENTROPY_LOCAL

__all__: list[str] = []

_ENERGY_LOCAL, _ENTROPY_LOCAL, _DIV_Q_OVER_THETA = ENERGY_LOCAL, ENTROPY_LOCAL, div_q_over_theta
_FREE_ENERGY_RHS = stress_power - rho_mass * theta_dot * eta - q_grad_theta / theta + eta_bar


@cache
def _thermoelastic_bar(seed: float) -> dict[str, Any]:
    """A 1D thermoelastic bar with Fourier conduction, in a random smooth motion and temperature.

    ψ(λ, θ) = (µ/ρ0)(λ²/2 − ln λ − 1/2) + c (θ − θr − θ ln(θ/θr)) − (β/ρ0)(θ − θr) ln λ per unit mass,
    the stress σ = ρ λ ∂ψ/∂λ and the entropy η = −∂ψ/∂θ (a material that obeys Coleman-Noll), the
    heat flux q = −k ∂θ/∂x with k > 0 and a non-compliant entropy source η̄ > 0: an admissible
    material, whose dissipation η̄ + k |∂θ/∂x|²/θ is known. Every rate is a derivative in time at
    fixed X of the fields themselves (SymPy, then lambdified), never the chain rule of the record.
    """
    rng = np.random.default_rng(int(1e6 * seed))
    mu_, c_, beta_, k_, theta_r, rho0 = rng.uniform(0.5, 2.0, 6)
    w = rng.uniform(-1.5, 1.5, 4)
    phase = rng.uniform(0, 2 * math.pi, 4)
    X, t_ = _X_REF, _T_TIME
    position = X + 0.15 * sp.sin(1.3 * X + w[0] * t_ + phase[0]) + 0.1 * t_ * sp.cos(X + phase[1])
    temperature = 1.2 + 0.4 * sp.sin(2.1 * X + w[1] * t_ + phase[2]) + 0.2 * sp.cos(w[2] * t_ + phase[3])
    stretch = sp.diff(position, X)
    lam, th = sp.Symbol("lam", positive=True), sp.Symbol("th", positive=True)
    psi = (
        mu_ / rho0 * (lam**2 / 2 - sp.log(lam) - sp.Rational(1, 2))
        + c_ * (th - theta_r - th * sp.log(th / theta_r))
        - beta_ / rho0 * (th - theta_r) * sp.log(lam)
    )
    density = rho0 / stretch
    fields = {lam: stretch, th: temperature}
    stress = (density * lam * sp.diff(psi, lam)).subs(fields)
    entropy = (-sp.diff(psi, th)).subs(fields)
    gradient = sp.diff(temperature, X) / stretch  # ∂θ/∂x
    flux = -k_ * gradient
    source = 0.1 + 0.3 * sp.sin(X + 3 * t_ + phase[1]) ** 2
    exprs = {
        "P_T": stress * sp.diff(stretch, t_) / stretch,  # σ ∂v/∂x, with ∂v/∂x = λ̇/λ
        "rho_t": density,
        "theta_dot": sp.diff(temperature, t_),
        "eta": entropy,
        "q_grad_theta": flux * gradient,
        "theta": temperature,
        "eta_bar": source,
        "psi_dot": sp.diff(psi.subs(fields), t_),
        "dissipation": source + k_ * gradient**2 / temperature,
    }
    return {name: lambdified((X, t_), e, "numpy") for name, e in exprs.items()}


def _run_free_energy(d: Derivation, p: Mapping[str, float]) -> Slack:
    bar = _thermoelastic_bar(p["seed"])
    X, t_ = np.meshgrid(np.linspace(0.0, 1.0, 7), np.linspace(0.0, p["t_end"], 5))
    values = {name: np.broadcast_to(fn(X, t_), X.shape) for name, fn in bar.items()}
    lhs = d.lhs_twin(rho_t=values["rho_t"], psi_dot=values["psi_dot"])
    rhs = d.twin(**{name: values[name] for name in d.twin.names})
    return Slack(d.slack(lhs, rhs), values["dissipation"])


@chapter.register("1.47")
def clausius_duhem() -> Derivation:
    """Clausius-Duhem inequality ρ ψ̇ ≤ T : Ḟ F⁻¹ − ρ θ̇ η − q·∇θ/θ + η̄, from (1.44), (1.46) (1.47)."""
    x1, x2, x3 = sp.symbols("x1:4", real=True)
    fields = [sp.Function(f"q{i}")(x1, x2, x3) for i in range(1, 4)]
    temperature = sp.Function("theta", positive=True)(x1, x2, x3)
    coordinates = (x1, x2, x3)
    divergence = sum(sp.diff(f, c) for f, c in zip(fields, coordinates, strict=True))
    ratio_divergence = sum(sp.diff(f / temperature, c) for f, c in zip(fields, coordinates, strict=True))
    flux_gradient = sum(f * sp.diff(temperature, c) for f, c in zip(fields, coordinates, strict=True))
    fields_named = (_DIV_Q_OVER_THETA, div_q, q_grad_theta, theta)
    fields_are = (ratio_divergence, divergence, flux_gradient, temperature)
    # ψ, ε, θ, η along the motion (θ and η: the functions that the symbols θ, η name), and their rates
    free = tuple(
        sp.Function(name, **assumptions)(_T_TIME)
        for name, assumptions in (("psi", {}), ("epsilon", {}), ("theta", {"positive": True}), ("eta", {}))
    )
    rates = (psi_dot, eps_dot, theta_dot, eta_dot)
    return Derivation(
        title="The free-energy imbalance (Clausius-Duhem)",
        section="1.3.2",
        assumptions=("The local laws (1.44) and (1.46); θ > 0; the free energy density ψ = ε − θη.",),
        steps=(
            Step(
                _eq(temperature * ratio_divergence, divergence - flux_gradient / temperature),
                "θ ∇·(q/θ) = ∇·q − q·∇θ/θ, on explicit fields q(x), θ(x)",
                display=(
                    r"\theta\,\nabla\cdot\Big(\frac{\mathbf{q}}{\theta}\Big) = \nabla\cdot\mathbf{q} -"
                    r" \frac{\mathbf{q}\cdot\nabla\theta}{\theta}"
                ),
                op="identity",
            ),
            Step(
                _eq(sp.Matrix(fields_named), sp.Matrix(fields_are)),
                "the names: ∇·(q/θ), ∇·q and q·∇θ of the fields q(x), θ(x)",
                display=(
                    r"\nabla\cdot(\mathbf{q}/\theta),\ \nabla\cdot\mathbf{q},\ \mathbf{q}\cdot\nabla\theta,"
                    r"\ \theta \text{ of the fields } \mathbf{q}(\mathbf{x}),\ \theta(\mathbf{x})"
                ),
                premise=True,
            ),
            Step(
                _eq(_DIV_Q_OVER_THETA, (div_q - q_grad_theta / theta) / theta),
                "so ∇·(q/θ) = (∇·q − q·∇θ/θ)/θ",
                using=tuple(zip(fields_named, fields_are, strict=True)),
                by=(1, 2),
            ),
            Step(
                _eq(free[0], free[1] - free[2] * free[3]),
                "the free energy density ψ := ε − θη",
                premise=True,
            ),
            Step(
                _eq(sp.Matrix(rates), sp.Matrix([sp.Derivative(f, _T_TIME) for f in free])),
                "the rates ψ̇, ε̇, θ̇, η̇ along the motion",
                display=r"(\dot{\psi}, \dot{\varepsilon}, \dot{\theta}, \dot{\eta})"
                r" = \frac{d}{dt}(\psi, \varepsilon, \theta, \eta)",
                premise=True,
            ),
            Step(
                _eq(psi_dot, eps_dot - theta_dot * eta - theta * eta_dot),
                "ψ = ε − θη, differentiated",
                using=(
                    (psi_dot, sp.Derivative(free[0], _T_TIME)),
                    (free[0], free[1] - free[2] * free[3]),
                    *((r, sp.Derivative(f, _T_TIME)) for r, f in zip(rates[1:], free[1:], strict=True)),
                    (theta, free[2]),
                    (eta, free[3]),
                ),
                by=(4, 5),
                op="differentiate",
            ),
            Step(
                _eq(_ENTROPY_SLACK, _ENTROPY_LOCAL.lhs - _ENTROPY_LOCAL.rhs),
                "s: the slack of the entropy imbalance (1.46)",
                premise=True,
            ),
            Step(
                sp.GreaterThan(_ENTROPY_SLACK, 0, evaluate=False),
                "(1.46): s >= 0",
                using=((_ENTROPY_SLACK, _ENTROPY_LOCAL.lhs - _ENTROPY_LOCAL.rhs),),
                by=("1.46", 7),
            ),
            Step(
                sp.LessThan(rho_mass * psi_dot, _FREE_ENERGY_RHS),
                "with ψ̇, ε̇ from (1.44), η̇ from the slack and ∇·(q/θ): the slack of (1.47) is θ s >= 0",
                using=(
                    (psi_dot, eps_dot - theta_dot * eta - theta * eta_dot),
                    (eps_dot, _ENERGY_LOCAL.rhs / rho_mass),
                    (eta_dot, (_ENTROPY_LOCAL.rhs + _ENTROPY_SLACK) / rho_mass),
                    (_DIV_Q_OVER_THETA, (div_q - q_grad_theta / theta) / theta),
                ),
                by=(6, "1.44", 7, 3, 8),
            ),
        ),
        result=sp.LessThan(rho_mass * psi_dot, _FREE_ENERGY_RHS),
        printed=sp.LessThan(rho_mass * psi_dot, _FREE_ENERGY_RHS),
        verdict="agrees",
        note="Since θ > 0, (1.47) holds exactly when (1.46) does: they are the same statement. The "
        "extraction drops the bar of the last term, the non-compliant entropy source η̄.",
        parameters=(
            Parameter.of(stress_power),
            Parameter.of(rho_mass),
            Parameter.of(theta_dot),
            Parameter.of(eta),
            Parameter.of(q_grad_theta),
            Parameter.of(theta),
            Parameter.of(eta_bar),
        ),
        checks=(
            _check(
                "admissible states of a 1D thermoelastic bar with Fourier conduction (σ = ρλ ∂ψ/∂λ, η = "
                "−∂ψ/∂θ, q = −k ∂θ/∂x, η̄ > 0) in a random motion and temperature, every rate a derivative "
                "at fixed X: the record's slack against the dissipation η̄ + k |∂θ/∂x|²/θ",
                _run_free_energy,
                {"seed": (0.0, 1.0), "t_end": (0.2, 2.0)},
                tolerance=1e-12,
            ),
        ),
    )


# ===================================================================== §1.3.5 the stress power of F = AG
def _double_dot(left: sp.Matrix, right: sp.Matrix) -> sp.Expr:
    """X : Y = tr(Xᵀ Y) = Σ X_ij Y_ij."""
    return sum(left[i, j] * right[i, j] for i in range(3) for j in range(3))


#: Ḟ F⁻¹ with Ḟ = ȦG + AĠ and F = AG, the inverse of the product left unevaluated
_FDOT_FINV = sp.MatMul(_Ad_M * _G_M + _A_M * _Gd_M, sp.Inverse(_A_M * _G_M))


def _run_power_split(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    rng = np.random.default_rng(int(1e6 * p["seed"]))
    A = np.eye(3) * p["scale"] + 0.4 * rng.standard_normal((3, 3))
    G = np.eye(3) / p["scale"] + 0.4 * rng.standard_normal((3, 3))
    A_dot, G_dot, T = (rng.standard_normal((3, 3)) for _ in range(3))
    F = A @ G
    F_dot = A_dot @ G + A @ G_dot  # the product rule on F = AG
    J_ = abs(np.linalg.det(F))
    reference = J_ * np.sum(T * (F_dot @ np.linalg.inv(F)))  # J T : Ḟ F⁻¹, primitive
    values = {"J": J_}
    for symbols, matrix in (
        (T_entries, T),
        (A_entries, A),
        (A_dot_entries, A_dot),
        (L_entries, G_dot @ np.linalg.inv(G)),
    ):
        values.update({s.name: float(v) for s, v in zip(symbols, matrix.ravel(), strict=True)})
    return d.twin(**values), reference


@chapter.register("1.55")
def stress_power_split() -> Derivation:
    """The stress power of F = AG splits, J T : Ḟ F⁻¹ = J T A⁻ᵀ : Ȧ + J Aᵀ T A⁻ᵀ : Ġ G⁻¹ (1.55)."""
    A, A_dot, T = (sp.ImmutableMatrix(3, 3, entries) for entries in (A_entries, A_dot_entries, T_entries))
    L = sp.ImmutableMatrix(3, 3, L_entries)
    A_inv = A.adjugate() / A.det()
    split = _double_dot(T * A_inv.T, A_dot) + _double_dot(A.T * T * A_inv.T, L)
    return Derivation(
        title="The stress power of F = AG: elastic and growth parts",
        section="1.3.5",
        assumptions=(
            "F = AG (1.35), so Ḟ = ȦG + AĠ; A, G, T general 3×3 (not symmetric, not diagonal); "
            "L_G = Ġ G⁻¹ the growth velocity gradient.",
        ),
        steps=(
            Step(
                _eq(_V_M, _Fd_M * _F_M.I),
                "V := Ḟ F⁻¹, the velocity gradient",
                premise=True,
            ),
            Step(
                _eq(_Fd_M, _Ad_M * _G_M + _A_M * _Gd_M),
                "F = AG (1.35) differentiated in time: Ḟ = ȦG + AĠ",
                premise=True,
            ),
            Step(
                _eq(_FDOT_FINV, _Ad_M * _A_M.I + _A_M * _Gd_M * _G_M.I * _A_M.I),
                "(ȦG + AĠ)(AG)⁻¹ = Ȧ A⁻¹ + A Ġ G⁻¹ A⁻¹, since (AG)⁻¹ = G⁻¹ A⁻¹ (matrix algebra)",
                op="identity",
            ),
            Step(_eq(_L_M, _Gd_M * _G_M.I), "L_G := Ġ G⁻¹, the growth velocity gradient", premise=True),
            Step(
                _eq(_V_M, _Ad_M * _A_M.I + _A_M * _L_M * _A_M.I),
                "so Ḟ F⁻¹ = Ȧ A⁻¹ + A L_G A⁻¹",
                using=(
                    (_V_M, _Fd_M * _F_M.I),
                    (_Fd_M, _Ad_M * _G_M + _A_M * _Gd_M),
                    (_F_M, _A_M * _G_M),
                    (_FDOT_FINV, _Ad_M * _A_M.I + _A_M * _Gd_M * _G_M.I * _A_M.I),
                    (_Gd_M * _G_M.I, _L_M),
                ),
                by=(1, 2, "1.35", 3, 4),
            ),
            Step(
                _eq(stress_power_J, J * _double_dot(T, sp.Matrix(_V_M))),
                "the stress power J T : Ḟ F⁻¹ = J Σ T_ij V_ij",
                display=r"J\,\mathbf{T} : \dot{\mathbf{F}}\mathbf{F}^{-1} = J\,\mathbf{T} : \mathbf{V}",
                premise=True,
            ),
            *(
                Step(_eq(symbol, explicit), f"{name} in its entries", premise=True)
                for symbol, explicit, name in ((_A_M, A, "A"), (_Ad_M, A_dot, "Ȧ"), (_L_M, L, "L_G"))
            ),
            Step(
                _eq(sp.Inverse(A), A_inv),
                "A⁻¹ = adj A / det A",
                display=r"\mathbf{A}^{-1} = \operatorname{adj}\mathbf{A}\,/\det\mathbf{A}",
                op="identity",
            ),
            Step(
                _eq(stress_power_J, J * (_double_dot(T, A_dot * A_inv) + _double_dot(T, A * L * A_inv))),
                "so J T : Ḟ F⁻¹ = J T : (Ȧ A⁻¹ + A L_G A⁻¹), in the entries",
                display=(
                    r"J\,\mathbf{T}:\dot{\mathbf{F}}\mathbf{F}^{-1} = J\,\mathbf{T}:\big(\dot{\mathbf{A}}"
                    r"\mathbf{A}^{-1} + \mathbf{A}\mathbf{L}_G\mathbf{A}^{-1}\big)"
                ),
                using=(
                    (_V_M, _Ad_M * _A_M.I + _A_M * _L_M * _A_M.I),
                    (_A_M, A),
                    (_Ad_M, A_dot),
                    (_L_M, L),
                    (sp.Inverse(A), A_inv),
                ),
                by=(7, 8, 9, 10, 5, 6),
            ),
            Step(
                _eq(_double_dot(T, A_dot * A_inv), _double_dot(T * A_inv.T, A_dot)),
                "T : Ȧ A⁻¹ = T A⁻ᵀ : Ȧ (trace cyclicity)",
                display=(
                    r"\mathbf{T} : \dot{\mathbf{A}}\mathbf{A}^{-1} = \mathbf{T}\mathbf{A}^{-"
                    r"\mathsf{T}} : \dot{\mathbf{A}}"
                ),
                op="identity",
            ),
            Step(
                _eq(_double_dot(T, A * L * A_inv), _double_dot(A.T * T * A_inv.T, L)),
                "T : A L_G A⁻¹ = Aᵀ T A⁻ᵀ : L_G (trace cyclicity)",
                display=(
                    r"\mathbf{T} : \mathbf{A}\mathbf{L}_G\mathbf{A}^{-1} = \mathbf{A}^{\mathsf{T}}"
                    r"\mathbf{T}\mathbf{A}^{-\mathsf{T}} : \mathbf{L}_G"
                ),
                op="identity",
            ),
            Step(
                sp.Eq(stress_power_J, J * split),
                "so J T : Ḟ F⁻¹ splits into the two parts",
                display=(
                    r"J\,\mathbf{T}:\dot{\mathbf{F}}\mathbf{F}^{-1} = J\,\mathbf{T}\mathbf{A}^{-\mathsf{T}}"
                    r":\dot{\mathbf{A}} + J\,\mathbf{A}^{\mathsf{T}}\mathbf{T}\mathbf{A}^{-\mathsf{T}}"
                    r":\mathbf{L}_G"
                ),
                using=(
                    (stress_power_J, J * (_double_dot(T, A_dot * A_inv) + _double_dot(T, A * L * A_inv))),
                    (_double_dot(T, A_dot * A_inv), _double_dot(T * A_inv.T, A_dot)),
                    (_double_dot(T, A * L * A_inv), _double_dot(A.T * T * A_inv.T, L)),
                ),
                by=(12, 13, 11),
            ),
        ),
        result=sp.Eq(stress_power_J, J * split),
        printed=sp.Eq(stress_power_J, J * split),
        display=sp.Eq(
            stress_power_J,
            shown(
                "split_55",
                r"J\,\mathbf{T}\mathbf{A}^{-\mathsf{T}} : \dot{\mathbf{A}} + J\,\mathbf{A}^{\mathsf{T}}"
                r"\mathbf{T}\mathbf{A}^{-\mathsf{T}} : \dot{\mathbf{G}}\mathbf{G}^{-1}",
                "J T A⁻ᵀ : Ȧ + J Aᵀ T A⁻ᵀ : Ġ G⁻¹",
            ),
        ),
        verdict="agrees",
        note="Checked in the entries of general 3×3 matrices (the numeric twin takes J and the entries "
        "T_ij, A_ij, Ȧ_ij and L_ij, with L = Ġ G⁻¹, by name). Aᵀ T A⁻ᵀ is the stress conjugate to "
        "growth; it is not symmetric in general.",
        parameters=(
            Parameter.of(J),
            *(Parameter.of(s) for s in (*T_entries, *A_entries, *A_dot_entries, *L_entries)),
        ),
        checks=(
            _check(
                "numpy: J tr(Tᵀ Ḟ F⁻¹) with F = AG, Ḟ = ȦG + AĠ for random general A, G, Ȧ, Ġ, T",
                _run_power_split,
                {"seed": (0.0, 1.0), "scale": (0.6, 2.0)},
                tolerance=1e-9,
            ),
        ),
    )


# ===================================================================== §1.3.5 the growth law (1.63)
def _run_dissipation(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    rng = np.random.default_rng(int(1e6 * p["seed"]))
    stretches = rng.uniform(0.5, 2.0, 2)
    A = np.diag([stretches[0], stretches[1], 1.0 / (stretches[0] * stretches[1])])  # J_A = 1
    G = np.diag(rng.uniform(0.5, 2.0, 3))
    T, T_star = np.diag(rng.uniform(-2.0, 2.0, 3)), np.diag(rng.uniform(-2.0, 2.0, 3))
    source = rng.uniform(-1.0, 1.0)
    G_dot = (T - T_star) @ G  # the growth law (1.63)
    P_r = np.linalg.det(A) * T @ np.linalg.inv(A).T  # (1.60) with ρ_r = 1
    mandel = A.T @ P_r
    reference = np.sum(mandel * (G_dot @ np.linalg.inv(G))) + np.linalg.det(A) * source
    values = {s.name: float(v) for s, v in zip(principal_stresses, np.diag(T), strict=True)}
    values.update({s.name: float(v) for s, v in zip(target_stresses, np.diag(T_star), strict=True)})
    return d.twin(eta_bar=source, **values), reference


@chapter.register("1.64")
def growth_law_dissipation() -> Derivation:
    """The dissipation of Ġ = (T − T*) G for diagonal, incompressible growth, Σ tᵢ² − Σ tᵢ tᵢ* + η̄ (1.64)."""
    t_i, s_i = principal_stresses, target_stresses
    T, T_star = sp.ImmutableMatrix(sp.diag(*t_i)), sp.ImmutableMatrix(sp.diag(*s_i))
    stretches = sp.symbols("a1:3", positive=True)
    A = sp.ImmutableMatrix(sp.diag(stretches[0], stretches[1], 1 / (stretches[0] * stretches[1])))
    det_A = sp.Determinant(A)
    P_M, M_M, L_M, T_M, Ts_M = _P_M, _MR_M, _L_M, _T_M, _Ts_M
    result = sum(x**2 for x in t_i) - sum(x * y for x, y in zip(t_i, s_i, strict=True)) + eta_bar
    plane = {t_i[2]: 0, s_i[2]: 0}
    printed = t_i[0] ** 2 + t_i[1] ** 2 + t_i[0] * s_i[0] + t_i[1] * s_i[1] + eta_bar
    return Derivation(
        title="Dissipation of the growth law Ġ = (T − T*) G, diagonal and incompressible",
        section="1.3.5",
        assumptions=(
            "(1.62) M_r : Ġ G⁻¹ + J_A η̄ >= 0 with the Mandel stress M_r = Aᵀ P_r, P_r = J_A T A⁻ᵀ "
            "(1.60), ρ_r = 1.",
            "The growth law (1.63) Ġ = (T − T*) G; G, Ġ, T, T* diagonal; incompressible, J_A = 1.",
        ),
        steps=(
            Step(_eq(det_A, 1), "incompressible diagonal A: det A = 1", op="identity"),
            Step(_eq(J_A, det_A), "J_A := det A", premise=True),
            Step(
                _eq(P_M, J_A * T * A.inv().T),
                "(1.60): the Piola stress P_r = J_A T A⁻ᵀ (ρ_r = 1)",
                display=r"\mathbf{P}_r = J_A\,\mathbf{T}\mathbf{A}^{-\mathsf{T}}",
                premise=True,
            ),
            Step(
                _eq(M_M, A.T * P_M),
                "the Mandel stress M_r := Aᵀ P_r (1.61)",
                display=r"\mathbf{M}_r = \mathbf{A}^{\mathsf{T}}\mathbf{P}_r",
                premise=True,
            ),
            Step(
                _eq(M_M, T),
                "diagonal A and T commute: M_r = J_A Aᵀ T A⁻ᵀ = T",
                display=r"\mathbf{M}_r = J_A\,\mathbf{A}^{\mathsf{T}}\mathbf{T}\mathbf{A}^{-\mathsf{T}}"
                r" = \mathbf{T} = \operatorname{diag}(t_1, t_2, t_3)",
                using=((P_M, J_A * T * A.inv().T), (J_A, det_A), (det_A, sp.S.One)),
                by=(4, 3, 1, 2),
            ),
            Step(_eq(L_M, _Gd_M * _G_M.I), "L_G := Ġ G⁻¹", premise=True),
            Step(_eq(T_M, T), "T = diag(t1, t2, t3)", premise=True),
            Step(_eq(Ts_M, T_star), "T* = diag(t1*, t2*, t3*)", premise=True),
            Step(
                _eq(L_M, T - T_star),
                "(1.63): Ġ G⁻¹ = (T − T*) G G⁻¹ = T − T*",
                display=r"\dot{\mathbf{G}}\mathbf{G}^{-1} = \mathbf{T} - \mathbf{T}^*",
                using=((_Gd_M, (T_M - Ts_M) * _G_M), (T_M, T), (Ts_M, T_star)),
                by=(6, "1.63", 7, 8),
            ),
            Step(
                _eq(dissipation, sp.Trace(M_M.T * L_M) + J_A * eta_bar),
                "D_G := M_r : Ġ G⁻¹ + J_A η̄, the dissipation of (1.62)",
                display=r"D_G = \mathbf{M}_r : \dot{\mathbf{G}}\mathbf{G}^{-1} + J_A\bar{\eta}",
                premise=True,
            ),
            Step(
                sp.Eq(dissipation, result),
                "so the dissipation is T : (T − T*) + η̄",
                using=((M_M, T), (L_M, T - T_star), (J_A, det_A), (det_A, sp.S.One)),
                by=(10, 5, 9, 1, 2),
            ),
        ),
        result=sp.Eq(dissipation, result),
        printed=sp.Eq(dissipation, printed),
        verdict="erratum",
        agreement=lambda res, prn: sp.simplify(res.rhs.subs(plane) - prn.rhs) == 0,
        note="T : (T − T*) = Σ tᵢ² − Σ tᵢ tᵢ*: the cross terms enter with a minus sign. The extracted "
        "(1.64) has t1² + t2² + t1 t1* + t2 t2* (two components: the plane case t3 = t3* = 0), while "
        "its left-hand side, T : (T − T*), keeps the minus. The chapter's conclusion survives the "
        "correction: Σ tᵢ² >= 0 cannot violate the inequality, while −Σ tᵢ tᵢ* is negative wherever "
        "T and T* are aligned, and there an entropy source η̄ is needed. The last term is the "
        "non-compliant entropy source η̄ (the extraction drops its bar and J_A = 1). Why an erratum and "
        "not extraction damage: the extraction keeps every other minus sign of this line, and the "
        "chapter's next sentence ('t1 t1* + t2 t2* can potentially become negative') reads the cross "
        "terms with a plus.",
        parameters=(
            *(Parameter(s, meaning=f"principal stress {s.name} (any real)") for s in t_i),
            *(Parameter(s, meaning=f"target stress {s.name} (any real)") for s in s_i),
            Parameter.of(eta_bar),
        ),
        checks=(
            _check(
                "numpy: M_r = Aᵀ (J_A T A⁻ᵀ) for a random incompressible diagonal A, Ġ from (1.63) for a "
                "random diagonal G, then M_r : Ġ G⁻¹ + J_A η̄",
                _run_dissipation,
                {"seed": (0.0, 1.0)},
                tolerance=1e-12,
            ),
        ),
    )
