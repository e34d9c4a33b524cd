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
    _DIV_TV,
    _ENERGY_DOTS,
    _ENERGY_RATE,
    _ENTROPY_SLACK,  # noqa: F401  (the thermodynamics module takes it from here)
    _EPS,
    _HEAT_IN,
    _HEAT_OUT,
    _HEAT_VOLUME,
    _KIN,
    _KIN_DOT,
    _N_TV,
    _NONCOMPLIANT,
    _POWER,
    _Q_NORMAL,
    _T_GRAD_V,
    _TRACTION,
    T_entries,
    _dA,
    _dV,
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
    velocity,
)
from ..symbols import x_coords as _X
from ._body import _BODY_SPACE, _args, _Body1D, _x

__all__: list[str] = []

_INF = math.inf

#: the local laws, shared with the thermodynamics module (1.47)
ENERGY_LOCAL = sp.Eq(rho_mass * eps_dot, stress_power + rho_mass * r_heat - div_q + eps_bar)
ENTROPY_LOCAL = sp.GreaterThan(
    rho_mass * eta_dot, rho_mass * r_heat / theta - div_q_over_theta + (eps_bar - eta_bar) / theta
)
MOMENTUM_LOCAL = sp.Eq(rho_mass * accel, b_force + div_T + p_bar)
MASS_LOCAL = sp.Eq(rho_dot + rho_mass * div_v, growth_rate * rho_mass)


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
_REYNOLDS = (
    "Reynolds' transport theorem, d/dt ∫_Ωt φ dV = ∫_Ωt (φ̇ + φ ∇·v) dV (stated: in 1D the Leibniz rule on "
    "an interval whose ends move with the flow, in 3D with the divergence theorem)"
)


def _mass_steps() -> tuple[Step, ...]:
    """Steps 1–3: the local mass balance, from (1.37) with Reynolds' theorem for φ = ρ."""
    change = sp.Derivative(_integral(rho_mass), t)
    rate = _integral(rho_dot + rho_mass * div_v)
    balance = _eq(rate, _integral(rho_mass * growth_rate))
    return (
        Step(_eq(change, rate), f"{_REYNOLDS}, for φ = ρ", premise=True),
        Step(
            balance,
            "in the mass balance (1.37)",
            using=((rate, change), (change, _integral(rho_mass * growth_rate))),
            by=(1, "1.37"),
        ),
        Step(
            MASS_LOCAL,
            "Ωt is arbitrary and the integrands continuous, so they agree: the local mass balance",
            by=(2,),
            op="localise",
            every=_dV,
        ),
    )


def _transport(f: sp.Expr, f_dot: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """d/dt ∫ ρf dV and its Reynolds form ∫ (ρ̇ f + ρ ḟ + ρ f ∇·v) dV, for f per unit mass."""
    return (
        sp.Derivative(_integral(rho_mass * f), t),
        _integral(rho_dot * f + rho_mass * f_dot + rho_mass * f * div_v),
    )


def _transport_steps(f: sp.Expr, f_dot: sp.Expr, name: str) -> tuple[Step, ...]:
    """Steps 4–5: Reynolds' theorem for φ = ρf, and the compliant source γρf cancelled by the mass
    balance (step 3): ∫ (ρf)˙ + ρf ∇·v − γρf dV = ∫ ρḟ dV."""
    change, rate = _transport(f, f_dot)
    return (
        Step(_eq(change, rate), f"{_REYNOLDS}, for φ = {name}, with (ρf)˙ = ρ̇ f + ρ ḟ", premise=True),
        Step(
            _eq(rate - _integral(growth_rate * rho_mass * f), _integral(rho_mass * f_dot)),
            "the mass balance turns ρ̇ f + ρ f ∇·v into γρf: the compliant source γρf cancels",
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


def _momentum_steps() -> tuple[Step, ...]:
    """(1.41) from (1.40), one component: Reynolds' theorem, the mass balance, the divergence theorem."""
    change, rate = _transport(velocity, accel)
    balance = _integral(b_force) + _integral(_TRACTION, _dA) + _integral(growth_rate * rho_mass * velocity)
    balance += _integral(p_bar)
    local = _integral(b_force) + _integral(div_T) + _integral(p_bar)
    reynolds = (
        _integral(b_force)
        + _integral(div_T)
        + _integral(growth_rate * rho_mass * velocity)
        + _integral(p_bar)
    )
    integral = _eq(_integral(rho_mass * accel), local)
    return (
        *_mass_steps(),
        *_transport_steps(velocity, accel, "ρv"),
        Step(_eq(change, balance), "(1.40), one component", premise=True),
        Step(
            _eq(_integral(_TRACTION, _dA), _integral(div_T)), "the divergence theorem (stated)", premise=True
        ),
        Step(
            _eq(rate, reynolds),
            "Reynolds' theorem on the left of (1.40), the divergence theorem on the right",
            using=((rate, change), (change, balance), (_integral(div_T), _integral(_TRACTION, _dA))),
            by=(4, 6, 7),
        ),
        Step(
            integral,
            "the compliant source γρv cancels",
            using=(
                (_integral(rho_mass * accel), rate - _integral(growth_rate * rho_mass * velocity)),
                (rate, reynolds),
            ),
            by=(5, 8),
        ),
        Step(
            MOMENTUM_LOCAL,
            "Ωt is arbitrary and the integrands continuous, so they agree",
            by=(9,),
            op="localise",
            every=_dV,
        ),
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
        steps=_momentum_steps(),
        result=MOMENTUM_LOCAL,
        printed=MOMENTUM_LOCAL,
        verdict="agrees",
        note="Written for one component (v, b, ∇·T, p̄ stand for the i-th components). The compliant "
        "momentum source γρv cancels against the mass added to the domain, as the chapter says.",
        parameters=(
            Parameter.of(b_force),
            Parameter.of(div_T),
            Parameter.of(p_bar),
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
                _eq(angular_residual, moment_flux - _cross(x, divergence)[0]),
                "(1.42) localised: Reynolds' theorem and the mass balance cancel the compliant γρ x×v (as "
                "(x×v)˙ = v×v + x×v̇ = x×v̇), the divergence theorem turns ∮ x×Tn dA into ∫ ∂_l(x × T e_l) dV; "
                "what remains once x × (1.41) is subtracted is the residual m per unit volume (first "
                "component)",
                display=r"m_1 = \partial_l(\mathbf{x}\times\mathbf{T}\mathbf{e}_l)_1"
                r" - (\mathbf{x}\times\nabla\cdot\mathbf{T})_1",
                premise=True,
            ),
            Step(
                _eq(moment_flux - _cross(x, divergence)[0], T[2, 1] - T[1, 2]),
                "the product rule, first component: ∂_l(x × T e_l)₁ = (x × ∇·T)₁ + T32 − T23",
                op="identity",
            ),
            Step(
                _eq(angular_residual, T[2, 1] - T[1, 2]),
                "so the residual is the skew part of T: m₁ = T32 − T23 (m₂ = T13 − T31, m₃ = T21 − T12 by "
                "cyclic permutation); m = 0 for every domain makes T = Tᵀ",
                using=(
                    (angular_residual, moment_flux - _cross(x, divergence)[0]),
                    (moment_flux - _cross(x, divergence)[0], T[2, 1] - T[1, 2]),
                ),
                by=(1, 2),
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
                _eq(_ENERGY_RATE, _POWER + _HEAT_VOLUME + _HEAT_IN + _COMPLIANT + _NONCOMPLIANT),
                "the first law: E + K changes by the mechanical power, the heat supplied in the volume and "
                "through the boundary, and the compliant and non-compliant sources",
                premise=True,
            ),
            Step(
                _eq(_HEAT_IN, -_HEAT_OUT),
                "n is the outward normal, so q·n > 0 is heat leaving: the heat entering through ∂Ωt is "
                "− ∮ q·n dA (in 1D, q(x1) − q(x2)), the convention of (1.45)",
                premise=True,
            ),
            Step(
                _ENERGY_INTEGRAL,
                "so the heating is Q = ∫ ρr dV − ∮ q·n dA",
                using=(
                    (_ENERGY_RATE, _POWER + _HEAT_VOLUME + _HEAT_IN + _COMPLIANT + _NONCOMPLIANT),
                    (_HEAT_IN, -_HEAT_OUT),
                ),
                by=(1, 2),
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
            Parameter.of(s) for s in (_POWER, _HEAT_VOLUME, _HEAT_OUT, _COMPLIANT, _NONCOMPLIANT)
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


def _energy_steps() -> tuple[Step, ...]:
    """(1.44) from (1.43): its integrals written out, Reynolds' theorem with the mass balance, the
    divergence theorem, ∇·(Tv) = (∇·T)·v + T : ∇v, (½|v|²)˙ = v·v̇ and v · (1.41)."""
    v_t = sp.Matrix([sp.Function(f"v{i}", real=True)(t) for i in range(1, 4)])
    T = _stress_fields()
    vf = sp.Matrix([sp.Function(f"v{i}")(*_X) for i in range(1, 4)])
    T_sym = T.subs({T[j, i]: T[i, j] for i in range(3) for j in range(i + 1, 3)})
    power_flux = sum(sp.diff((T_sym * vf)[j], _X[j]) for j in range(3))
    div_T3 = sp.Matrix([sum(sp.diff(T_sym[i, j], _X[j]) for j in range(3)) for i in range(3)])
    grad_v = sp.Matrix(3, 3, lambda i, j: sp.diff(vf[i], _X[j]))
    v_div_T = (vf.T * div_T3)[0]
    T_grad = sum(T_sym[i, j] * grad_v[i, j] for i in range(3) for j in range(3))
    kinetic, b_v, divT_v, pbar_v = _ENERGY_DOTS
    density_form = _energy_density_form()
    energy = _EPS + _KIN
    change, rate = _transport(energy, eps_dot + _KIN_DOT)
    compliant = _integral(growth_rate * rho_mass * energy)
    written = (
        _integral(b_v)
        + _integral(_N_TV, _dA)
        + _integral(rho_mass * r_heat)
        - _integral(_Q_NORMAL, _dA)
        + compliant
        + _integral(eps_bar + pbar_v)
    )
    local = (
        _integral(b_v)
        + _integral(divT_v + stress_power)
        + _integral(rho_mass * r_heat)
        - _integral(div_q)
        + _integral(eps_bar + pbar_v)
    )
    integral = _eq(_integral(rho_mass * (eps_dot + kinetic)), local)
    half_square = sp.Derivative((v_t.T * v_t)[0] / 2, t)
    v_dot_v = (v_t.T * v_t.diff(t))[0]
    return (
        *_mass_steps(),
        *_transport_steps(energy, eps_dot + _KIN_DOT, "ρ(ε + ½|v|²)"),
        Step(_eq(_ENERGY_RATE, change), "in (1.43): E + K = ∫ ρ(ε + ½|v|²) dV", premise=True),
        Step(_eq(_POWER, _integral(b_v) + _integral(_N_TV, _dA)), "P = ∫ b·v dV + ∮ n·Tv dA", premise=True),
        Step(_eq(_HEAT_VOLUME, _integral(rho_mass * r_heat)), "the heat supply ∫ ρr dV", premise=True),
        Step(_eq(_HEAT_OUT, _integral(_Q_NORMAL, _dA)), "the heat flux out, ∮ q·n dA", premise=True),
        Step(_eq(_COMPLIANT, compliant), "the compliant source ∫ γρ(ε + ½|v|²) dV", premise=True),
        Step(
            _eq(_NONCOMPLIANT, _integral(eps_bar + pbar_v)),
            "the non-compliant source ∫ (ε̄ + p̄·v) dV",
            premise=True,
        ),
        Step(
            _eq(change, written),
            "(1.43) with its integrals written out",
            using=(
                (change, _ENERGY_RATE),
                (_ENERGY_RATE, _ENERGY_INTEGRAL.rhs),
                (_POWER, _integral(b_v) + _integral(_N_TV, _dA)),
                (_HEAT_VOLUME, _integral(rho_mass * r_heat)),
                (_HEAT_OUT, _integral(_Q_NORMAL, _dA)),
                (_COMPLIANT, compliant),
                (_NONCOMPLIANT, _integral(eps_bar + pbar_v)),
            ),
            by=(6, "1.43", 7, 8, 9, 10, 11),
        ),
        Step(_eq(_integral(_N_TV, _dA), _integral(_DIV_TV)), "the divergence theorem (stated)", premise=True),
        Step(_eq(_integral(_Q_NORMAL, _dA), _integral(div_q)), "and for the heat flux", premise=True),
        Step(
            _eq(_DIV_TV, power_flux),
            "∇·(Tv) written out in the fields, T symmetric (1.42)",
            display=r"\nabla\cdot(\mathbf{T}\mathbf{v}) = \partial_j (T_{ij} v_i)",
            premise=True,
        ),
        Step(
            _eq(divT_v, v_div_T),
            "(∇·T)·v written out",
            display=r"(\nabla\cdot\mathbf{T})\cdot\mathbf{v} = v_i\,\partial_j T_{ij}",
            premise=True,
        ),
        Step(
            _eq(_T_GRAD_V, T_grad),
            "T : ∇v written out",
            display=r"\mathbf{T} : \nabla\mathbf{v} = T_{ij}\,\partial_j v_i",
            premise=True,
        ),
        Step(
            _eq(power_flux, v_div_T + T_grad),
            "the product rule on explicit fields",
            display=r"\partial_j (T_{ij} v_i) = v_i\,\partial_j T_{ij} + T_{ij}\,\partial_j v_i",
            op="identity",
        ),
        Step(
            _eq(_DIV_TV, divT_v + _T_GRAD_V),
            "∇·(Tv) = (∇·T)·v + T : ∇v for symmetric T",
            using=(
                (_DIV_TV, power_flux),
                (power_flux, v_div_T + T_grad),
                (divT_v, v_div_T),
                (_T_GRAD_V, T_grad),
            ),
            by=(18, 15, 16, 17),
        ),
        Step(
            _eq(_T_GRAD_V, stress_power),
            "the velocity gradient is ∇v = Ḟ F⁻¹, so T : ∇v = T : Ḟ F⁻¹",
            premise=True,
        ),
        Step(_eq(_KIN_DOT, half_square), "the rate of ½|v|² along the motion", premise=True),
        Step(_eq(kinetic, v_dot_v), "v·v̇ written out", premise=True),
        Step(
            _eq(half_square, v_dot_v),
            "(½|v|²)˙ = v · v̇",
            display=r"\frac{\mathrm{d}}{\mathrm{d}t}\,\tfrac{1}{2}|\mathbf{v}|^2"
            r" = \mathbf{v}\cdot\dot{\mathbf{v}}",
            op="identity",
        ),
        Step(
            _eq(_KIN_DOT, kinetic),
            "so the kinetic energy per unit mass changes at the rate v·v̇",
            using=((_KIN_DOT, half_square), (half_square, v_dot_v), (kinetic, v_dot_v)),
            by=(23, 21, 22),
        ),
        Step(
            integral,
            "Reynolds' theorem and the mass balance on the left (the compliant source cancels), the "
            "divergence theorem and ∇·(Tv) = (∇·T)·v + T : Ḟ F⁻¹ on the right",
            using=(
                (kinetic, _KIN_DOT),
                (_integral(rho_mass * (eps_dot + _KIN_DOT)), rate - compliant),
                (rate, change),
                (change, written),
                (_integral(_N_TV, _dA), _integral(_DIV_TV)),
                (_integral(_Q_NORMAL, _dA), _integral(div_q)),
                (_DIV_TV, divT_v + _T_GRAD_V),
                (_T_GRAD_V, stress_power),
            ),
            by=(24, 5, 4, 12, 13, 14, 19, 20),
        ),
        Step(
            density_form,
            "Ωt is arbitrary and the integrands continuous, so they agree: ρ(ε̇ + v·v̇) = b·v + v·∇·T + "
            "T:ḞF⁻¹ + ρr − ∇·q + ε̄ + p̄·v",
            by=(25,),
            op="localise",
            every=_dV,
        ),
        Step(
            _eq(rho_mass * kinetic, b_v + divT_v + pbar_v),
            "the momentum balance (1.41), dotted with v",
            premise=True,
        ),
        Step(
            ENERGY_LOCAL,
            "subtract the kinetic part: b·v, v·∇·T and p̄·v cancel",
            using=(
                (eps_dot, density_form.rhs / rho_mass - kinetic),
                (b_v, rho_mass * kinetic - divT_v - pbar_v),
            ),
            by=(26, 27),
        ),
    )


def _energy_density_form() -> sp.Equality:
    kinetic, b_v, divT_v, pbar_v = _ENERGY_DOTS
    return _eq(
        rho_mass * (eps_dot + kinetic),
        b_v + divT_v + stress_power + rho_mass * r_heat - div_q + eps_bar + pbar_v,
    )


@chapter.register("1.44")
def local_energy_balance() -> Derivation:
    """Local energy balance ρ ε̇ = T : Ḟ F⁻¹ + ρ r − ∇·q + ε̄, from (1.43) and (1.41) (1.44)."""
    return Derivation(
        title="Energy balance, local form",
        section="1.3.2",
        assumptions=(
            "(1.43) with the outward heat flux (− ∮ q·n dA, see the erratum there) for every material "
            "domain; the mass balance; the linear momentum balance (1.41); T = Tᵀ (1.42).",
        ),
        steps=_energy_steps(),
        result=ENERGY_LOCAL,
        printed=ENERGY_LOCAL,
        verdict="agrees",
        note="p̄ drops out of the local form, as the chapter notes, because b·v is replaced through (1.41). "
        "The sign − ∇·q follows from the outward flux − ∮ q·n dA, not from the printed (1.43).",
        parameters=(
            Parameter.of(stress_power),
            Parameter.of(rho_mass),
            Parameter.of(r_heat),
            Parameter.of(div_q),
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


def _entropy_steps() -> tuple[Step, ...]:
    """(1.46) from (1.45): Reynolds' theorem with the mass balance, the divergence theorem, and the
    localisation of an integral inequality over an arbitrary domain."""
    change, rate = _transport(eta, eta_dot)
    return (
        *_mass_steps(),
        *_transport_steps(eta, eta_dot, "ρη"),
        Step(
            _eq(_integral(_Q_NORMAL / theta, _dA), _integral(div_q_over_theta)),
            "the divergence theorem (stated)",
            premise=True,
        ),
        Step(
            sp.GreaterThan(
                _integral(rho_mass * eta_dot),
                _integral(rho_mass * r_heat / theta)
                - _integral(div_q_over_theta)
                + _integral((eps_bar - eta_bar) / theta),
            ),
            "(1.45) with Reynolds' theorem and the mass balance on the left (the compliant γρη cancels), "
            "the divergence theorem on the right",
            using=(
                (_integral(rho_mass * eta_dot), rate - _integral(growth_rate * rho_mass * eta)),
                (rate, change),
                (_integral(div_q_over_theta), _integral(_Q_NORMAL / theta, _dA)),
            ),
            by=("1.45", 4, 5, 6),
        ),
        Step(
            ENTROPY_LOCAL,
            "localisation: the imbalance holds for every material domain Ωt and its integrands are "
            "continuous, so they obey it at every point",
            by=(7,),
            op="localise",
            every=_dV,
        ),
    )


@chapter.register("1.46")
def local_entropy_imbalance() -> Derivation:
    """Local entropy imbalance ρ η̇ ≥ ρ r/θ − ∇·(q/θ) + (ε̄ − η̄)/θ, from (1.45) (1.46)."""
    return Derivation(
        title="Entropy imbalance, local form",
        section="1.3.2",
        assumptions=("(1.45) for every material domain; θ > 0 the absolute temperature; the mass balance.",),
        steps=_entropy_steps(),
        result=ENTROPY_LOCAL,
        printed=ENTROPY_LOCAL,
        verdict="agrees",
        note="The non-compliant sources enter as (ε̄ − η̄)/θ; the compliant γρη cancels with the mass balance.",
        parameters=(
            Parameter.of(rho_mass),
            Parameter.of(r_heat),
            Parameter.of(theta),
            Parameter.of(div_q_over_theta),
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
