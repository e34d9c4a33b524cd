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
from typing import Any

import numpy as np
import sympy as sp

from ._checks import sampled_check as _check
from ._derivation import Derivation, Step, chapter
from ._derivation import unevaluated_eq as _eq
from ._numeric import Parameter
from .balance import ENERGY_LOCAL, ENTROPY_LOCAL
from .symbols import (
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

__all__: list[str] = []

_ENERGY_LOCAL, _ENTROPY_LOCAL, _DIV_Q_OVER_THETA = ENERGY_LOCAL, ENTROPY_LOCAL, div_q_over_theta
_FREE_ENERGY_RHS = stress_power - rho_mass * theta_dot * eta - q_grad_theta / theta + eta_bar


def _run_free_energy(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    rng = np.random.default_rng(int(1e6 * p["seed"]))
    state = {
        name: rng.uniform(-2.0, 2.0)
        for name in ("P_T", "r_heat", "eps_bar", "eta_bar", "eta", "eta_dot", "theta_dot")
    }
    density = rng.uniform(0.5, 3.0)
    # smooth random fields q(x) (linear plus quadratic) and θ(x) > 0 around the point x = 0
    q1, q2 = rng.uniform(-1.0, 1.0, (3, 3)), rng.uniform(-1.0, 1.0, (3, 3, 3))
    t0, t1 = rng.uniform(0.5, 2.0), rng.uniform(-0.3, 0.3, 3)

    def q(x: np.ndarray) -> np.ndarray:
        return q1 @ x + np.einsum("ijk,j,k->i", q2, x, x) + np.array([0.3, -0.2, 0.1])

    def temperature(x: np.ndarray) -> float:
        return t0 + t1 @ x + 0.1 * x @ x

    h = 1e-5
    unit = np.eye(3)
    div_flux = sum((q(h * unit[i])[i] - q(-h * unit[i])[i]) / (2 * h) for i in range(3))
    div_ratio = sum(
        (q(h * unit[i])[i] / temperature(h * unit[i]) - q(-h * unit[i])[i] / temperature(-h * unit[i]))
        / (2 * h)
        for i in range(3)
    )
    gradient = np.array([(temperature(h * unit[i]) - temperature(-h * unit[i])) / (2 * h) for i in range(3)])
    theta_ = temperature(np.zeros(3))
    # ρ ε̇ from (1.44) at this state, and ψ̇ = ε̇ − θ̇ η − θ η̇ (ψ = ε − θη)
    energy_rate = (state["P_T"] + density * state["r_heat"] - div_flux + state["eps_bar"]) / density
    free_rate = energy_rate - state["theta_dot"] * state["eta"] - theta_ * state["eta_dot"]
    closed = (
        d.twin(
            P_T=state["P_T"],
            rho_t=density,
            theta_dot=state["theta_dot"],
            eta=state["eta"],
            q_grad_theta=float(q(np.zeros(3)) @ gradient),
            theta=theta_,
            eta_bar=state["eta_bar"],
        )
        - density * free_rate
    )
    # the slack of (1.46), multiplied by θ > 0, with ∇·(q/θ) by finite differences
    slack = theta_ * (
        density * state["eta_dot"]
        - (density * state["r_heat"] / theta_ - div_ratio + (state["eps_bar"] - state["eta_bar"]) / theta_)
    )
    return closed, slack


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
    slack_46 = theta * (_ENTROPY_LOCAL.lhs - _ENTROPY_LOCAL.rhs)
    return Derivation(
        label="1.47",
        title="The free-energy imbalance (Clausius-Duhem)",
        section="1.3.2",
        assumptions=("The local laws (1.44) and (1.46); θ > 0; the free energy density ψ = ε − θη.",),
        steps=(
            Step(
                _eq(temperature * ratio_divergence, divergence - flux_gradient / temperature),
                "θ ∇·(q/θ) = ∇·q − q·∇θ/θ, on explicit fields q(x), θ(x)",
            ),
            Step(
                _eq(psi_dot, eps_dot - theta_dot * eta - theta * eta_dot),
                "ψ = ε − θη, differentiated",
                premise=True,
            ),
            Step(
                _eq(_FREE_ENERGY_RHS - rho_mass * psi_dot, slack_46),
                "the slack of (1.47) is θ times the slack of (1.46), by (1.44) and the identity above",
                using=(
                    (psi_dot, eps_dot - theta_dot * eta - theta * eta_dot),
                    (eps_dot, _ENERGY_LOCAL.rhs / rho_mass),
                    (_DIV_Q_OVER_THETA, (div_q - q_grad_theta / theta) / theta),
                ),
            ),
        ),
        result=sp.LessThan(rho_mass * psi_dot, _FREE_ENERGY_RHS),
        printed=sp.LessThan(rho_mass * psi_dot, _FREE_ENERGY_RHS),
        verdict="agrees",
        agreement=lambda result, printed: sp.simplify(result.rhs - printed.rhs) == 0,
        note="Since θ > 0, (1.47) holds exactly when (1.46) does: they are the same statement. The "
        "extraction drops the bar of the last term, the non-compliant entropy source η̄.",
        parameters=(
            Parameter(stress_power, meaning="stress power T:F'F^-1 (any real)"),
            Parameter(rho_mass, 0, math.inf, meaning="density rho > 0"),
            Parameter(theta_dot, meaning="temperature rate (any real)"),
            Parameter(eta, meaning="entropy density (any real)"),
            Parameter(q_grad_theta, meaning="q . grad theta (any real)"),
            Parameter(theta, 0, math.inf, meaning="temperature theta > 0"),
            Parameter(eta_bar, meaning="non-compliant entropy source (any real)"),
        ),
        checks=(
            _check(
                "(1.46) times θ at random states, ∇·(q/θ) and ∇θ by finite differences of random smooth "
                "fields, against the slack of (1.47) with ρ ε̇ from (1.44)",
                _run_free_energy,
                {"seed": (0.0, 1.0)},
                tolerance=1e-7,
            ),
        ),
    )


# ===================================================================== §1.3.5 the stress power of F = AG
def _double_dot(left: sp.Matrix, right: sp.Matrix) -> sp.Expr:
    """X : Y = tr(Xᵀ Y) = Σ X_ij Y_ij."""
    return sum(left[i, j] * right[i, j] for i in range(3) for j in range(3))


_A_M, _G_M, _Ad_M, _Gd_M = (sp.MatrixSymbol(name, 3, 3) for name in ("A", "G", "Adot", "Gdot"))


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
    A, A_dot, T = (sp.Matrix(3, 3, entries) for entries in (A_entries, A_dot_entries, T_entries))
    L = sp.Matrix(3, 3, L_entries)
    A_inv = A.adjugate() / A.det()
    split = _double_dot(T * A_inv.T, A_dot) + _double_dot(A.T * T * A_inv.T, L)
    return Derivation(
        label="1.55",
        title="The stress power of F = AG: elastic and growth parts",
        section="1.3.5",
        assumptions=(
            "F = AG (1.35), so Ḟ = ȦG + AĠ; A, G, T general 3×3 (not symmetric, not diagonal); "
            "L_G = Ġ G⁻¹ the growth velocity gradient.",
        ),
        steps=(
            Step(
                _eq(
                    (_Ad_M * _G_M + _A_M * _Gd_M) * (_A_M * _G_M).I,
                    _Ad_M * _A_M.I + _A_M * _Gd_M * _G_M.I * _A_M.I,
                ),
                "Ḟ F⁻¹ = Ȧ A⁻¹ + A Ġ G⁻¹ A⁻¹, since Ḟ = ȦG + AĠ and (AG)⁻¹ = G⁻¹ A⁻¹ (matrix algebra)",
            ),
            Step(
                _eq(_double_dot(T, A_dot * A_inv), _double_dot(T * A_inv.T, A_dot)),
                "T : Ȧ A⁻¹ = T A⁻ᵀ : Ȧ (trace cyclicity)",
            ),
            Step(
                _eq(_double_dot(T, A * L * A_inv), _double_dot(A.T * T * A_inv.T, L)),
                "T : A L_G A⁻¹ = Aᵀ T A⁻ᵀ : L_G (trace cyclicity)",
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
        note="Written out in the entries of general matrices (the numeric twin takes J, T11 … T33, "
        "A11 … A33, Ad11 … Ad33 and L11 … L33, with L = Ġ G⁻¹). Aᵀ T A⁻ᵀ is the stress conjugate to "
        "growth; it is not symmetric in general.",
        parameters=(
            Parameter(J, 0, math.inf, meaning="J = det F > 0"),
            *(
                Parameter(s, meaning=f"entry {s.name} (any real)")
                for s in (*T_entries, *A_entries, *A_dot_entries, *L_entries)
            ),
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
    T, T_star = sp.diag(*t_i), sp.diag(*s_i)
    stretches = sp.symbols("a1:3", positive=True)
    A = sp.diag(stretches[0], stretches[1], 1 / (stretches[0] * stretches[1]))
    result = sum(x**2 for x in t_i) - sum(x * y for x, y in zip(t_i, s_i, strict=True)) + eta_bar
    plane = {t_i[2]: 0, s_i[2]: 0}
    printed = t_i[0] ** 2 + t_i[1] ** 2 + t_i[0] * s_i[0] + t_i[1] * s_i[1] + eta_bar
    return Derivation(
        label="1.64",
        title="Dissipation of the growth law Ġ = (T − T*) G, diagonal and incompressible",
        section="1.3.5",
        assumptions=(
            "(1.62) M_r : Ġ G⁻¹ + J_A η̄ >= 0 with the Mandel stress M_r = Aᵀ P_r, P_r = J_A T A⁻ᵀ "
            "(1.60), ρ_r = 1.",
            "The growth law (1.63) Ġ = (T − T*) G; G, Ġ, T, T* diagonal; incompressible, J_A = 1.",
        ),
        steps=(
            Step(_eq(A.det(), 1), "incompressible diagonal A"),
            Step(_eq(A.T * (A.det() * T * A.inv().T), T), "diagonal A and T commute: M_r = T"),
            Step(
                _eq(_Gd_M * _G_M.I, sp.MatrixSymbol("T", 3, 3) - sp.MatrixSymbol("T^*", 3, 3)),
                "(1.63): Ġ G⁻¹ = T − T*",
                premise=True,
            ),
            Step(_eq(_double_dot(T, T - T_star) + eta_bar, result), "M_r : Ġ G⁻¹ + η̄ = T : (T − T*) + η̄"),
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
            Parameter(eta_bar, meaning="non-compliant entropy source (any real)"),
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
