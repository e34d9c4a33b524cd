"""The balance laws of an open, growing body (§1.3.2): (1.40)–(1.46).

The integral statements (1.40), (1.42), (1.43), (1.45) are the chapter's primitive statements; the
local forms (1.41), (1.42) (symmetry of T), (1.44), (1.46) are derived from them here with two
theorems that are stated, not re-proved: Reynolds' transport theorem, d/dt ∫_Ωt φ dV = ∫_Ωt (φ̇ +
φ ∇·v) dV (its one-dimensional form is verified by SymPy's Leibniz rule), and the divergence theorem.
With the local mass balance ρ̇ + ρ ∇·v = γρ the compliant sources cancel, which is what the
chapter means by compliant. Every algebraic step is checked by SymPy.

The independent checks start from the integral statements on a material interval [x1(t), x2(t)] of a
one-dimensional body: random smooth fields, the interval's ends moved with the flow by scipy's
``solve_ivp``, and every integral of the balance taken by Gauss–Legendre quadrature in space and
time, in the time-integrated form (no derivative of an integral is taken numerically). The
angular-momentum check is three-dimensional: the surface and volume integrals of (1.42) on a box.

The printed (1.43) has the heat flux entering as + ∮ q·n dA; with n the outward normal, that
contradicts its own local form (1.44) (−∇·q) and the entropy imbalance (1.45), (1.46) (−∮ q·n/θ).
It is reported as an erratum with the corrected sign.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from .._checks import Residual, Slack
from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter, definition
from .._derivation import unevaluated_eq as _eq
from .._numeric import Parameter
from .._numeric import solve_ivp_strict as _solve_ivp
from ..symbols import (  # defined once there
    _COMPLIANT,
    _ENERGY_RATE,
    _ENTROPY_SLACK,
    _F_INV,
    _F_MASS,
    _F_MASS_DOT,
    _GRAD_V,
    _HEAT_OUT,
    _HEAT_VOLUME,
    _NONCOMPLIANT,
    _PHI,
    _PHI_DOT,
    _POWER,
    _Q_NORMAL,
    _TRACTION,
    T_entries,
    _dA,
    _dV,
    _symbol,
    accel,
    angular_residual,
    b_force,
    div_q,
    div_q_over_theta,
    div_T,
    div_v,
    eps_bar,
    eps_dot,
    eta,
    eta_bar,
    eta_dot,
    growth_rate,
    p_bar,
    r_heat,
    rho_dot,
    rho_mass,
    stress_power,
    t,
    theta,
)
from ._body import _BODY_SPACE, _args, _Body1D, _tt, _x

__all__: list[str] = []

_INF = math.inf

#: the local laws, shared with the thermodynamics module (1.47)
ENERGY_LOCAL = sp.Eq(rho_mass * eps_dot, stress_power + rho_mass * r_heat - div_q + eps_bar)
ENTROPY_LOCAL = sp.GreaterThan(
    rho_mass * eta_dot, rho_mass * r_heat / theta - div_q_over_theta + (eps_bar - eta_bar) / theta
)
MOMENTUM_LOCAL = sp.Eq(rho_mass * accel, b_force + div_T + p_bar)
MASS_LOCAL = sp.Eq(rho_dot + rho_mass * div_v, growth_rate * rho_mass)


# quantities that premises state in words of vectors and tensors (displayed, never computed with)
_F_DOT = _symbol("F_dot", r"\dot{\mathbf{F}}", "Ḟ", commutative=False)
_X_CROSS = {
    name: _symbol(f"x_cross_{name}", rf"\mathbf{{x}}\times{latex}", f"x×{text}", real=True)
    for name, latex, text in (
        ("v", r"\mathbf{v}", "v"),
        ("b", r"\mathbf{b}", "b"),
        ("Tn", r"\mathbf{T}\mathbf{n}", "Tn"),
        ("p", r"\bar{\mathbf{p}}", "p̄"),
    )
}


def _integral(expr: sp.Expr, element: sp.Symbol = _dV) -> sp.Integral:
    return sp.Integral(expr, element)


# the integrals of (1.43) over a material domain, as numbers (the twin's arguments)


def _run_momentum(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    body = _Body1D(p)
    f = body.fields
    rho, v = f["rho"], f["v"]
    # (1.40), time-integrated, on the material interval: everything from the primitive fields
    reference = (
        body.change(rho * v)
        - body.integrate(f["b"])
        - body.boundary(f["T"])
        - body.integrate(f["gamma"] * rho * v)
        - body.integrate(f["p_bar"])
    )
    sides = _args(body, rho_t=rho, v_dot=body.material(v))
    args = _args(body, b_f=f["b"], div_T=sp.diff(f["T"], _x), p_bar=f["p_bar"])
    lhs, rhs = d.lhs_twin, d.twin

    def local(xs: np.ndarray, ts: np.ndarray) -> Any:
        return lhs(**sides(xs, ts)) - rhs(**args(xs, ts))  # the record's own two sides

    return Residual(body.space_time(local), reference)


def _momentum_fields(body: _Body1D) -> sp.Expr:
    """The body force that (1.41) requires: b = ρ v̇ − ∂T/∂x − p̄ (b is free in rational mechanics)."""
    f = body.fields
    return f["rho"] * body.material(f["v"]) - sp.diff(f["T"], _x) - f["p_bar"]


def _energy_integrals(body: _Body1D, b: sp.Expr, r: sp.Expr) -> dict[str, np.ndarray]:
    """The integrals of (1.43) at the quadrature times: P, ∫ρr, ∮q·n, compliant, non-compliant."""
    f = body.fields
    rho, v = f["rho"], f["v"]
    return {
        "P_mech": body.at_times(b * v) + body.jump(f["T"] * v),
        "H_r": body.at_times(rho * r),
        "H_q": body.jump(f["q"]),
        "C_e": body.at_times(f["gamma"] * rho * (f["eps"] + v**2 / 2)),
        "N_e": body.at_times(f["eps_bar"] + f["p_bar"] * v),
    }


def _run_energy_integral(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    body = _Body1D(p)
    f = body.fields
    rho, v = f["rho"], f["v"]
    b = _momentum_fields(body)
    # r as (1.44) requires: ρ r = ρ ε̇ − T ∂v/∂x + ∂q/∂x − ε̄
    r = (rho * body.material(f["eps"]) - f["T"] * sp.diff(v, _x) + sp.diff(f["q"], _x) - f["eps_bar"]) / rho
    rates = d.twin(**_energy_integrals(body, b, r))
    return float(rates @ body.time_weights), body.change(rho * (f["eps"] + v**2 / 2))


def _run_energy_lattice(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    """A lattice of heat-conducting cells, energy bookkept cell by cell, against (1.43) on a segment.

    Cells of width h carry the energy ρ c θ h; heat flows from each cell to the next at the rate
    k (θ_j − θ_{j+1})/h, from hot to cold (k > 0): the continuum flux q, heat flowing along +x. Each
    cell also gains mass at the rate γ_j (bringing its own energy per unit mass) and energy from a
    supply ρ r_j and a non-compliant source ε̄_j. Nothing mechanical (v = 0, so P = 0). The record's
    d(E + K)/dt, integrated in time, against the change of the segment's energy.
    """
    rng = np.random.default_rng(int(1e6 * p["seed"]))
    cells, width = 40, p["length"] / 40
    heat_capacity, conductivity = rng.uniform(0.5, 2.0), p["k"]
    phases = rng.uniform(0, 2 * math.pi, 3)
    centres = (np.arange(cells) + 0.5) * width

    def supply(time: float) -> np.ndarray:  # ρ r, random smooth in space and time
        return np.sin(3 * centres + phases[0] + time)

    def growth(time: float) -> np.ndarray:  # γ, the relative rate of mass gain
        return 0.2 * np.cos(2 * centres + phases[1] - time)

    def source(time: float) -> np.ndarray:  # ε̄
        return 0.5 * np.sin(centres + phases[2] + 2 * time)

    def fluxes(state: np.ndarray) -> np.ndarray:
        mass, energy = state[:cells], state[cells : 2 * cells]
        temperature = energy / (mass * heat_capacity)
        return conductivity * (temperature[:-1] - temperature[1:]) / width  # interior faces, along +x

    first, last = 10, 30  # the segment: cells 10 … 29, inside the lattice
    segment = slice(first, last)

    def record(time: float, mass: np.ndarray, energy: np.ndarray, flow: np.ndarray) -> float:
        return d.twin(
            P_mech=0.0,
            H_r=float(np.sum(width * supply(time)[segment])),
            H_q=float(flow[last] - flow[first]),  # ∮ q·n: out at the right end, in at the left
            C_e=float(np.sum((growth(time) * energy)[segment])),
            N_e=float(np.sum(width * source(time)[segment])),
        )

    def rhs(time: float, state: np.ndarray) -> np.ndarray:
        mass, energy = state[:cells], state[cells : 2 * cells]
        flow = np.concatenate(([0.0], fluxes(state[: 2 * cells]), [0.0]))  # insulated outer faces
        gained = growth(time) * mass  # new mass, at the cell's own energy per unit mass
        rate = flow[:-1] - flow[1:] + width * (supply(time) + source(time)) + gained * energy / mass
        # the last component integrates the record's d(E + K)/dt along the same solution
        return np.concatenate((gained, rate, [record(time, mass, energy, flow)]))

    start_temperature = 1.0 + 0.5 * np.sin(5 * centres / p["length"] + phases[0])
    mass0 = np.full(cells, width)
    state0 = np.concatenate((mass0, heat_capacity * mass0 * start_temperature, [0.0]))
    end = _solve_ivp(rhs, (0.0, p["t_end"]), state0, rtol=1e-13, atol=1e-15).y[:, -1]
    change = end[cells + first : cells + last].sum() - state0[cells + first : cells + last].sum()
    return float(end[-1]), float(change)


def _run_energy_local(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    body = _Body1D(p)
    f = body.fields
    rho, v = f["rho"], f["v"]
    b = _momentum_fields(body)
    # the residual of the (corrected) integral law (1.43), time-integrated
    parts = _energy_integrals(body, b, f["r"])
    supply = parts["P_mech"] + parts["H_r"] - parts["H_q"] + parts["C_e"] + parts["N_e"]
    reference = body.change(rho * (f["eps"] + v**2 / 2)) - float(supply @ body.time_weights)
    sides = _args(body, rho_t=rho, eps_dot=body.material(f["eps"]))
    args = _args(
        body,
        P_T=f["T"] * sp.diff(v, _x),
        rho_t=rho,
        r_heat=f["r"],
        div_q=sp.diff(f["q"], _x),
        eps_bar=f["eps_bar"],
    )
    lhs, rhs = d.lhs_twin, d.twin
    return Residual(body.space_time(lambda xs, ts: lhs(**sides(xs, ts)) - rhs(**args(xs, ts))), reference)


def _run_entropy_local(d: Derivation, p: Mapping[str, float]) -> Slack:
    body = _Body1D(p)
    f = body.fields
    rho, temperature = f["rho"], f["theta"]
    # admissible states: a random positive entropy production s(x, t), and the heat supply r that the
    # states then need (r is free in rational thermodynamics); everything else random
    production = sp.Float(0.1) + (f["eta_bar"] + 2) ** 2 / 4
    heat = (
        temperature
        / rho
        * (
            rho * body.material(f["eta"])
            + sp.diff(f["q"] / temperature, _x)
            - (f["eps_bar"] - f["eta_bar"]) / temperature
            - production
        )
    )
    # the slack of the integral imbalance (1.45), time-integrated on the moving interval: > 0 here
    supply = (
        body.integrate(rho * heat / temperature)
        - body.boundary(f["q"] / temperature)
        + body.integrate(f["gamma"] * rho * f["eta"])
        + body.integrate((f["eps_bar"] - f["eta_bar"]) / temperature)
    )
    reference = body.change(rho * f["eta"]) - supply
    sides = _args(body, rho_t=rho, eta_dot=body.material(f["eta"]))
    args = _args(
        body,
        rho_t=rho,
        r_heat=heat,
        theta=temperature,
        div_q_over_theta=sp.diff(f["q"] / temperature, _x),
        eps_bar=f["eps_bar"],
        eta_bar=f["eta_bar"],
    )
    lhs, rhs = d.lhs_twin, d.twin
    closed = body.space_time(lambda xs, ts: d.slack(lhs(**sides(xs, ts)), rhs(**args(xs, ts))))
    return Slack(closed, reference)


# ============================================================== the derivation steps
_phi, _qf = sp.Function("phi"), sp.Function("q")
_x1, _x2 = sp.Function("x_1"), sp.Function("x_2")


def _reynolds_steps(density: sp.Expr, name: str) -> tuple[Step, ...]:
    """Reynolds' theorem for ∫ φ: the 1D Leibniz rule (checked), the 3D statement (stated)."""
    phi = _phi(_x, _tt)
    moving = sp.Integral(phi, (_x, _x1(_tt), _x2(_tt)))
    return (
        Step(
            _eq(
                sp.Derivative(moving, _tt),
                sp.Integral(sp.Derivative(phi, _tt), (_x, _x1(_tt), _x2(_tt)))
                + phi.subs(_x, _x2(_tt)) * sp.Derivative(_x2(_tt), _tt)
                - phi.subs(_x, _x1(_tt)) * sp.Derivative(_x1(_tt), _tt),
            ),
            "Reynolds in 1D: the Leibniz rule on a material interval, whose ends move with ẋᵢ = v(xᵢ, t)",
            op="identity",
        ),
        Step(
            _eq(sp.Derivative(_integral(_PHI), t), _integral(_PHI_DOT + _PHI * div_v)),
            f"Reynolds' transport theorem in 3D, here with φ = {name} (stated: the 1D case above plus the "
            "divergence theorem)",
            premise=True,
        ),
        Step(MASS_LOCAL, "the local mass balance: (1.37) with Reynolds' theorem, Ωt arbitrary", premise=True),
        Step(
            _eq(
                (rho_dot * _F_MASS + rho_mass * _F_MASS_DOT)
                + rho_mass * _F_MASS * div_v
                - growth_rate * rho_mass * _F_MASS,
                rho_mass * _F_MASS_DOT,
            ),
            "for any f per unit mass: (ρf)˙ + ρf ∇·v − γρf = ρḟ by the mass balance, so d/dt ∫ρf dV = "
            "∫ (ρḟ + γρf) dV and the compliant source γρf cancels",
            using=((rho_dot, growth_rate * rho_mass - rho_mass * div_v),),
            by=(3,),
        ),
    )


@chapter.register("1.40")
def momentum_integral() -> Derivation:
    """Linear momentum balance of a material domain with compliant and non-compliant sources (1.40)."""
    v, b, p = (sp.Symbol(n, real=True) for n in ("v", "b", "pbar"))
    T_n = sp.Symbol("Tn", real=True)
    relation = _eq(
        sp.Derivative(_integral(rho_mass * v), t),
        _integral(b) + _integral(T_n, _dA) + _integral(growth_rate * rho_mass * v) + _integral(p),
    )
    return definition(
        "Linear momentum balance, integral form",
        "1.3.2",
        relation,
        "Ωt a material domain; body force b, traction Tn (Cauchy's postulate), the compliant source γρv "
        "carried by the added mass, and the non-compliant source p̄.",
        "The primitive statement of §1.3.2 for momentum; (1.41) is derived from it.",
    )


@chapter.register("1.41")
def momentum_local() -> Derivation:
    """Local linear momentum balance ρ v̇ = b + ∇·T + p̄, from (1.40) and the mass balance (1.41)."""
    return Derivation(
        title="Linear momentum balance, local form",
        section="1.3.2",
        assumptions=(
            "(1.40) for every material domain Ωt; the mass balance (1.37) with the growth rate γ.",
            "Fields smooth enough for Reynolds' transport theorem and the divergence theorem.",
        ),
        steps=(
            *_reynolds_steps(rho_mass * accel, "ρv"),
            Step(
                _eq(_integral(_TRACTION, _dA), _integral(div_T)),
                "the divergence theorem (stated)",
                premise=True,
            ),
            Step(
                _eq(rho_mass * accel - b_force - div_T - p_bar, 0),
                "∫_Ωt (ρ v̇ − b − ∇·T − p̄) dV = 0 for every Ωt, so the continuous integrand vanishes",
                premise=True,
            ),
            Step(
                _eq(rho_mass * accel, b_force + div_T + p_bar),
                "solve for ρ v̇",
                solves=sp.Eq(rho_mass * accel - b_force - div_T - p_bar, 0),
                by=(6,),
            ),
        ),
        result=MOMENTUM_LOCAL,
        printed=MOMENTUM_LOCAL,
        verdict="agrees",
        note="Written for one component (v, b, ∇·T, p̄ stand for the i-th components). The compliant "
        "momentum source γρv cancels against the mass added to the domain, as the chapter says.",
        parameters=(
            Parameter(b_force, meaning="body force component (any real)"),
            Parameter(div_T, meaning="component of div T (any real)"),
            Parameter(p_bar, meaning="non-compliant momentum source component (any real)"),
        ),
        checks=(
            _check(
                "the integral law (1.40), time-integrated on a material interval of a 1D body moved by "
                "SciPy ODE integration, random smooth fields, Gauss-Legendre quadrature; against ∫∫ "
                "(lhs − rhs) dx dt of "
                "the record",
                _run_momentum,
                _BODY_SPACE,
                tolerance=1e-9,
            ),
        ),
    )


# ----------------------------------------------------------------- angular momentum (1.42)
_X = sp.symbols("x1:4", real=True)


def _stress_fields() -> sp.Matrix:
    return sp.Matrix(3, 3, lambda i, j: sp.Function(f"T{i + 1}{j + 1}")(*_X))


def _cross(u: sp.Matrix, w: sp.Matrix) -> sp.Matrix:
    return sp.Matrix([u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]])


@cache
def _box_rule(points: int = 6) -> tuple[np.ndarray, np.ndarray]:
    return np.polynomial.legendre.leggauss(points)


def _run_angular(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    rng = np.random.default_rng(int(1e6 * p["seed"]))
    const, lin, quad_ = (
        rng.uniform(-1, 1, (3, 3)),
        rng.uniform(-1, 1, (3, 3, 3)),
        rng.uniform(-1, 1, (3, 3, 3)),
    )

    def stress(x: np.ndarray) -> np.ndarray:  # x: (..., 3) -> (..., 3, 3), a non-symmetric field
        return const + np.einsum("ijk,...k->...ij", lin, x) + np.einsum("ijk,...k->...ij", quad_, x**2)

    def divergence(x: np.ndarray) -> np.ndarray:  # (∇·T)_i = ∂_j T_ij, by hand from the polynomial
        return np.einsum("ijj->i", lin) + 2 * np.einsum("ijj,...j->...i", quad_, x)

    centre, half = rng.uniform(-2, 2, 3), p["size"]
    nodes, weights = _box_rule()
    grid = centre + half * np.stack(np.meshgrid(nodes, nodes, nodes, indexing="ij"), axis=-1)
    w3 = np.einsum("i,j,k->ijk", weights, weights, weights) * half**3
    # static: v = 0, and b + p̄ = −∇·T from (1.41); the (1.42) residual is ∮ x×Tn − ∫ x×∇·T
    volume_term = np.einsum("ijk,ijkc->c", w3, np.cross(grid, divergence(grid)))
    surface = np.zeros(3)
    w2 = np.outer(weights, weights) * half**2
    for axis in range(3):
        others = [a for a in range(3) if a != axis]
        for sign in (1.0, -1.0):
            face = np.empty((len(nodes), len(nodes), 3))
            face[..., axis] = centre[axis] + sign * half
            face[..., others[0]] = centre[others[0]] + half * nodes[:, None]
            face[..., others[1]] = centre[others[1]] + half * nodes[None, :]
            normal = np.zeros(3)
            normal[axis] = sign
            traction = stress(face) @ normal
            surface += np.einsum("ij,ijc->c", w2, np.cross(face, traction))
    reference = (surface - volume_term)[0]
    T = stress(grid)
    closed = float(np.sum(w3 * d.twin(T23=T[..., 1, 2], T32=T[..., 2, 1])))
    return closed, reference


@chapter.register("1.42")
def angular_momentum() -> Derivation:
    """Angular momentum localised with (1.41): the residual is the skew part of T, so T = Tᵀ (1.42)."""
    T = _stress_fields()
    x = sp.Matrix(_X)
    v, v_dot = sp.Matrix(sp.symbols("v1:4", real=True)), sp.Matrix(sp.symbols("vd1:4", real=True))
    divergence = sp.Matrix([sum(sp.diff(T[i, j], _X[j]) for j in range(3)) for i in range(3)])
    # ∮ x × Tn dA = ∫ ∂_l (x × T e_l) dV: the integrand of the divergence theorem, first component
    moment_flux = sum(sp.diff(_cross(x, T[:, l_])[0], _X[l_]) for l_ in range(3))
    T23, T32 = T_entries[5], T_entries[7]
    return Derivation(
        title="Angular momentum: the residual is the skew part of T, so T is symmetric",
        section="1.3.2",
        assumptions=(
            "(1.42) for every material domain, moments about the origin; no separate non-compliant "
            "couple (the chapter puts it into p̄); the linear momentum balance (1.41) holds.",
        ),
        steps=(
            Step(
                _eq(
                    sp.Derivative(_integral(rho_mass * _X_CROSS["v"]), t),
                    _integral(_X_CROSS["b"])
                    + _integral(_X_CROSS["Tn"], _dA)
                    + _integral(growth_rate * rho_mass * _X_CROSS["v"])
                    + _integral(_X_CROSS["p"]),
                ),
                "(1.42), the balance of angular momentum about the origin",
                premise=True,
            ),
            Step(
                _eq(sp.MatAdd(_cross(v, v), _cross(x, v_dot), evaluate=False), _cross(x, v_dot)),
                "(x × v)˙ = ẋ × v + x × v̇ = x × v̇, since ẋ = v: with Reynolds and the mass balance the "
                "left side is ∫ (ρ x×v̇ + γρ x×v) dV and the compliant term cancels",
                display=r"\dot{\mathbf{x}} \times \mathbf{v} + \mathbf{x} \times \dot{\mathbf{v}}"
                r" = \mathbf{v} \times \mathbf{v} + \mathbf{x} \times \dot{\mathbf{v}}"
                r" = \mathbf{x} \times \dot{\mathbf{v}}",
                op="identity",
            ),
            Step(
                _eq(moment_flux - _cross(x, divergence)[0], T[2, 1] - T[1, 2]),
                "divergence theorem on x × Tn, first component: ∂_l(x × T e_l)₁ = (x × ∇·T)₁ + T32 − T23",
                op="identity",
            ),
            Step(
                _eq(T23, T32),
                "Ω arbitrary: the residual below vanishes, m = 0, so T23 = T32 (and cyclically): T = Tᵀ",
                solves=sp.Eq(T32 - T23, 0),
            ),
            Step(
                _eq(angular_residual, T[2, 1] - T[1, 2]),
                "subtract x × (1.41): the residual of (1.42) per unit volume is m₁ = T32 − T23 (m₂ = T13 − "
                "T31, m₃ = T21 − T12 by cyclic permutation)",
                using=((angular_residual, moment_flux - _cross(x, divergence)[0]),),
            ),
        ),
        result=sp.Eq(angular_residual, T32 - T23),
        printed=sp.Eq(T23, T32),
        verdict="agrees",
        agreement=lambda res, prn: sp.simplify(res.rhs - (prn.rhs - prn.lhs)) == 0,
        note="The chapter states only the conclusion T = Tᵀ; the result recorded here is the local "
        "residual m₁ = T32 − T23 of (1.42) once (1.41) holds, whose vanishing for every domain is that "
        "symmetry (the printed form, m = 0).",
        parameters=(
            Parameter(T23, meaning="stress entry T23 (any real)"),
            Parameter(T32, meaning="T32 (any real)"),
        ),
        checks=(
            _check(
                "the integrals of (1.42) on a box, by Gauss-Legendre on the six faces and the volume, for a "
                "random non-symmetric polynomial T (static, b + p̄ = −∇·T), against ∫ m₁ dV",
                _run_angular,
                {"seed": (0.0, 1.0), "size": (0.1, 1.0)},
                tolerance=1e-11,
            ),
        ),
    )


# ----------------------------------------------------------------- energy (1.43), (1.44)
_ENERGY_INTEGRAL = sp.Eq(_ENERGY_RATE, _POWER + _HEAT_VOLUME - _HEAT_OUT + _COMPLIANT + _NONCOMPLIANT)
_ENERGY_INTEGRAL_PRINTED = sp.Eq(_ENERGY_RATE, _POWER + _HEAT_VOLUME + _HEAT_OUT + _COMPLIANT + _NONCOMPLIANT)


@chapter.register("1.43")
def energy_integral() -> Derivation:
    """Energy balance of a material domain, d(E + K)/dt = P + ∫ρr − ∮q·n + sources (1.43)."""
    return Derivation(
        title="Energy balance, integral form: the heat flux leaves through the outward normal",
        section="1.3.2",
        assumptions=(
            "E + K = ∫ ρ(ε + ½|v|²) dV over a material domain; P = ∫ b·v dV + ∮ n·Tv dA; n the outward "
            "normal, so q·n > 0 is heat leaving the body; compliant source γρ(ε + ½|v|²), non-compliant "
            "ε̄ + p̄·v.",
        ),
        steps=(
            Step(
                _eq(
                    -(_qf(_x2(_tt)) - _qf(_x1(_tt))),
                    -sp.Integral(sp.Derivative(_qf(_x), _x), (_x, _x1(_tt), _x2(_tt))),
                ),
                "in 1D the outward flux through the ends, q(x2) − q(x1), is ∫ ∂q/∂x dx: − ∮ q·n dA "
                "localises to the − ∇·q of (1.44); the printed + ∮ q·n would give + ∇·q",
                op="identity",
            ),
            Step(
                _ENERGY_INTEGRAL,
                "the first law, stated: the heating is Q = ∫ ρr dV − ∮ q·n dA, the same convention as (1.45)",
                premise=True,
            ),
        ),
        result=_ENERGY_INTEGRAL,
        printed=_ENERGY_INTEGRAL_PRINTED,
        verdict="erratum",
        note="The printed (1.43) adds + ∮ q·n dA. With n outward, that is heat flowing in along q, and "
        "localising it gives + ∇·q, not the − ∇·q of the chapter's own local form (1.44); the entropy "
        "imbalance (1.45) writes − ∮ q·n/θ dA and (1.46) − ∇·(q/θ), the outward convention. The check "
        "takes fields obeying (1.41) and (1.44) and finds the time-integrated (1.43) exact with − ∮ q·n "
        "and off by 2 ∫∫ [q] dt with the printed +. Why an erratum and not extraction damage: the sign is "
        "printed explicitly (the extraction keeps the minus signs of (1.45)). Only the statement of the "
        "balance is affected; (1.44) onwards are right.",
        parameters=tuple(
            Parameter(s, meaning=f"{s.name}: an integral over the domain at time t (any real)")
            for s in (_POWER, _HEAT_VOLUME, _HEAT_OUT, _COMPLIANT, _NONCOMPLIANT)
        ),
        checks=(
            _check(
                "a lattice of conducting cells (heat flows from hot to cold, k > 0), growing and heated, "
                "with its energy bookkept cell by cell (SciPy ODE integration): the change of a "
                "segment's energy against "
                "the record integrated in time",
                _run_energy_lattice,
                {"seed": (0.0, 1.0), "length": (0.5, 3.0), "k": (0.1, 2.0), "t_end": (0.2, 2.0)},
                tolerance=1e-9,
            ),
            _check(
                "consistency with the local laws: 1D body, b from (1.41) and r from (1.44), the integrals of "
                "(1.43) at each time by Gauss-Legendre on the interval moved by SciPy ODE "
                "integration; ∫ d(E+K)/dt dt "
                "against E + K at the ends",
                _run_energy_integral,
                _BODY_SPACE,
                tolerance=1e-9,
            ),
        ),
    )


@chapter.register("1.44")
def local_energy_balance() -> Derivation:
    """Local energy balance ρ ε̇ = T : Ḟ F⁻¹ + ρ r − ∇·q + ε̄, from (1.43) and (1.41) (1.44)."""
    v_t = sp.Matrix([sp.Function(f"v{i}", real=True)(t) for i in range(1, 4)])
    T = _stress_fields()
    vf = sp.Matrix([sp.Function(f"v{i}")(*_X) for i in range(1, 4)])
    T_sym = T.subs({T[j, i]: T[i, j] for i in range(3) for j in range(i + 1, 3)})
    power_flux = sum(sp.diff((T_sym * vf)[j], _X[j]) for j in range(3))
    div_T3 = sp.Matrix([sum(sp.diff(T_sym[i, j], _X[j]) for j in range(3)) for i in range(3)])
    grad_v = sp.Matrix(3, 3, lambda i, j: sp.diff(vf[i], _X[j]))
    kinetic = _symbol("v_dot_vdot", r"\mathbf{v}\cdot\dot{\mathbf{v}}", "v·v̇", real=True)
    b_v = _symbol("b_dot_v", r"\mathbf{b}\cdot\mathbf{v}", "b·v", real=True)
    divT_v = _symbol("divT_dot_v", r"(\nabla\cdot\mathbf{T})\cdot\mathbf{v}", "(∇·T)·v", real=True)
    pbar_v = _symbol("pbar_dot_v", r"\bar{\mathbf{p}}\cdot\mathbf{v}", "p̄·v", real=True)
    density_form = _eq(
        rho_mass * (eps_dot + kinetic),
        b_v + divT_v + stress_power + rho_mass * r_heat - div_q + eps_bar + pbar_v,
    )
    return Derivation(
        title="Energy balance, local form",
        section="1.3.2",
        assumptions=(
            "(1.43) with the outward heat flux (− ∮ q·n dA, see the erratum there) for every material "
            "domain; the mass balance; the linear momentum balance (1.41); T = Tᵀ (1.42).",
        ),
        steps=(
            *_reynolds_steps(rho_mass * eps_dot, "ρ(ε + ½|v|²)"),
            Step(
                _eq(
                    power_flux,
                    (vf.T * div_T3)[0] + sum(T_sym[i, j] * grad_v[i, j] for i in range(3) for j in range(3)),
                ),
                "∇·(Tv) = v·(∇·T) + T : ∇v for symmetric T, on explicit fields (∮ n·Tv dA = ∫ ∇·(Tv) dV)",
                display=(
                    r"\nabla\cdot(\mathbf{T}\mathbf{v}) = \mathbf{v}\cdot(\nabla\cdot\mathbf{T}) + "
                    r"\mathbf{T} : \nabla\mathbf{v}"
                ),
                op="identity",
            ),
            Step(
                _eq(_GRAD_V, _F_DOT * _F_INV),
                "the velocity gradient, so T : ∇v = T : Ḟ F⁻¹",
                premise=True,
            ),
            Step(
                density_form,
                "the integrand of (1.43) after Reynolds: ρ(ε̇ + v·v̇) = b·v + v·∇·T + T:ḞF⁻¹ + ρr − ∇·q + ε̄ "
                "+ p̄·v, Ωt arbitrary",
                premise=True,
            ),
            Step(
                _eq(density_form.lhs - density_form.rhs, rho_mass * eps_dot - ENERGY_LOCAL.rhs),
                "b·v from (1.41), ρ v·v̇ = b·v + v·∇·T + p̄·v: the kinetic terms and p̄·v cancel",
                using=((b_v, rho_mass * kinetic - divT_v - pbar_v),),
            ),
            Step(
                _eq(sp.Derivative((v_t.T * v_t)[0] / 2, t), (v_t.T * v_t.diff(t))[0]),
                "(½|v|²)˙ = v · v̇",
                display=r"\frac{\mathrm{d}}{\mathrm{d}t}\,\tfrac{1}{2}|\mathbf{v}|^2"
                r" = \mathbf{v}\cdot\dot{\mathbf{v}}",
                op="identity",
            ),
            Step(
                ENERGY_LOCAL,
                "subtract the kinetic part, ρ v·v̇ = b·v + (∇·T)·v + p̄·v by (1.41)",
                using=(
                    (eps_dot, density_form.rhs / rho_mass - kinetic),
                    (b_v, rho_mass * kinetic - divT_v - pbar_v),
                ),
                by=(8,),
            ),
        ),
        result=ENERGY_LOCAL,
        printed=ENERGY_LOCAL,
        verdict="agrees",
        note="p̄ drops out of the local form, as the chapter notes, because b·v is replaced through (1.41). "
        "The sign − ∇·q follows from the outward flux − ∮ q·n dA, not from the printed (1.43).",
        parameters=(
            Parameter.of(stress_power),
            Parameter.of(rho_mass),
            Parameter.of(r_heat),
            Parameter(div_q, meaning="div q (any real)"),
            Parameter.of(eps_bar),
        ),
        checks=(
            _check(
                "1D body, b from (1.41): the residual of the integral law (1.43, outward flux), "
                "time-integrated on the interval moved by SciPy ODE integration, against ∫∫ (lhs − "
                "rhs) dx dt of the "
                "record",
                _run_energy_local,
                _BODY_SPACE,
                tolerance=1e-9,
            ),
        ),
    )


# ----------------------------------------------------------------- entropy (1.45), (1.46)
@chapter.register("1.45")
def entropy_integral() -> Derivation:
    """Entropy imbalance of a material domain with compliant and non-compliant sources (1.45)."""
    q_n = _Q_NORMAL
    relation = sp.GreaterThan(
        sp.Derivative(_integral(rho_mass * eta), t),
        _integral(rho_mass * r_heat / theta)
        - _integral(q_n / theta, _dA)
        + _integral(growth_rate * rho_mass * eta)
        + _integral((eps_bar - eta_bar) / theta),
    )
    return definition(
        "Entropy imbalance, integral form",
        "1.3.2",
        relation,
        "Ωt a material domain, θ > 0, n the outward normal; compliant source γρη, non-compliant (ε̄ − η̄)/θ.",
        "The primitive statement of the second law; (1.46) is derived from it.",
    )


@chapter.register("1.46")
def local_entropy_imbalance() -> Derivation:
    """Local entropy imbalance ρ η̇ ≥ ρ r/θ − ∇·(q/θ) + (ε̄ − η̄)/θ, from (1.45) (1.46)."""
    slack = rho_mass * eta_dot - ENTROPY_LOCAL.rhs
    return Derivation(
        title="Entropy imbalance, local form",
        section="1.3.2",
        assumptions=("(1.45) for every material domain; θ > 0 the absolute temperature; the mass balance.",),
        steps=(
            *_reynolds_steps(rho_mass * eta_dot, "ρη"),
            Step(
                _eq(_integral(_Q_NORMAL / theta, _dA), _integral(div_q_over_theta)),
                "the divergence theorem (stated)",
                premise=True,
            ),
            Step(
                _eq(_ENTROPY_SLACK, slack),
                "∫_Ωt s dV >= 0 for every Ωt, with this integrand s: a continuous integrand is then "
                "non-negative, s >= 0 (else a small domain where it is negative violates (1.45))",
                premise=True,
            ),
            Step(
                ENTROPY_LOCAL,
                "so the local imbalance holds, with slack s >= 0",
                using=((eta_dot, (ENTROPY_LOCAL.rhs + _ENTROPY_SLACK) / rho_mass),),
                by=(6,),
            ),
        ),
        result=ENTROPY_LOCAL,
        printed=ENTROPY_LOCAL,
        verdict="agrees",
        note="The non-compliant sources enter as (ε̄ − η̄)/θ; the compliant γρη cancels with the mass balance.",
        parameters=(
            Parameter.of(rho_mass),
            Parameter.of(r_heat),
            Parameter.of(theta),
            Parameter(div_q_over_theta, meaning="div(q/theta) (any real)"),
            Parameter.of(eps_bar),
            Parameter.of(eta_bar),
        ),
        checks=(
            _check(
                "1D body at admissible states (a random positive entropy production, the heat supply it "
                "needs): the slack of the integral imbalance (1.45), time-integrated on the interval moved "
                "by SciPy ODE integration, against ∫∫ of the record's slack",
                _run_entropy_local,
                _BODY_SPACE,
                tolerance=1e-9,
            ),
        ),
    )
