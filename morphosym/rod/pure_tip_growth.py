"""§1.2.2: pure growth (uniform and exponential) and tip growth in a zone of length a."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._numeric import ArrayLike
from .._numeric import solve_ivp_strict as _solve_ivp
from ..symbols import (
    L0,
    S0,
    G_of,
    a,
    dl,
    dt,
    gamma,
    gamma_i,
    gamma_of,
    gamma_prev,
    k,
    l,
    l_dot,
    l_of,
    lambda_,
    s,
    s_of,
    step_stretch,
    t,
    t_i,
    t_prev,
)
from ..symbols import l1_of as _L_EXP
from ..symbols import l2_of as _L_LIN
from ..symbols import t_switch as _T_S
from ._common import P_L0, P_S0, P_a, P_dt, P_k, P_t

# ===================================================================== §1.2.2 pure growth
_GROWTH_SPACE = {"k": (0.05, 3.0), "T": (0.1, 3.0), "L0": (0.1, 10.0)}


def _pure_growth_numeric(rate: Callable[[float], float], times: np.ndarray, length: float) -> np.ndarray:
    """s(S0 = length, t) for pure growth: ODE integration of ∂γ/∂t = G(γ), γ(0) = 1; s = ∫ γ dS0 by quad."""
    from scipy.integrate import quad

    solution = _solve_ivp(lambda _, y: [rate(y[0])], (0.0, float(times[-1])), [1.0], dense_output=True)
    growth = solution.sol
    return np.array([quad(lambda _, tt=tt: growth(tt)[0], 0.0, length)[0] for tt in times])


def _run_uniform_growth(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    times = np.linspace(0.0, p["T"], 7)
    reference = _pure_growth_numeric(lambda g: 1.0, times, 1.0)
    return d.twin(t=times), reference


def _run_uniform_position(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    times = np.linspace(0.0, p["T"], 7)
    reference = _pure_growth_numeric(lambda g: 1.0, times, p["L0"])
    return d.twin(t=times, S0=p["L0"]), reference


def _run_exponential_position(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    times = np.linspace(0.0, p["T"], 7)
    reference = _pure_growth_numeric(lambda g: p["k"] * g, times, p["L0"])
    name = "S0" if "S0" in d.twin.names else "L0"
    return d.twin(t=times, k=p["k"], **{name: p["L0"]}), reference


def _run_exponential_mpmath(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    rate, length = mpmath.mpf(p["k"]), mpmath.mpf(p["L0"])
    growth = mpmath.odefun(lambda _, g: rate * g, 0, mpmath.mpf(1))
    times = [mpmath.mpf(p["T"]) * j / 3 for j in range(1, 4)]
    reference = [mpmath.quad(lambda _, tt=tt: growth(tt), [0, length]) for tt in times]
    closed = [d.twin.mp(t=tt, k=rate, L0=length) for tt in times]
    return closed, reference


def _pure_growth_steps(law: sp.Basic, growth: str, solving: str) -> tuple[tuple[Step, ...], sp.Basic]:
    """G = law and γ(0) = 1 (premises), and the solution of (1.3) with them: three steps."""
    equation = sp.Eq(sp.Derivative(gamma_of(t), t), law.subs(gamma, gamma_of(t)))
    solution = sp.dsolve(equation, gamma_of(t), ics={gamma_of(0): 1})
    notation = ((gamma, gamma_of(t)),) if law.has(gamma) else ()
    steps = (
        Step(sp.Eq(G_of(gamma, s, S0), law), growth, premise=True),
        Step(sp.Eq(gamma_of(0), 1), "the initial configuration is the reference: γ(0) = 1", premise=True),
        Step(
            solution,
            solving,
            ode=(equation, {gamma_of(0): 1}),
            using=((G_of(gamma, s, S0), law), *notation, (gamma_of(0), sp.Integer(1))),
            by=("1.3", 1, 2),
        ),
    )
    return steps, solution.rhs


def _position_steps(
    first: int, value: sp.Basic, source: int | str, stretch: tuple[tuple[sp.Basic, sp.Basic], ...]
) -> tuple[Step, ...]:
    """From pure growth λ = γ, (1.1), the growth stretch γ = ``value`` (uniform in S0; the step or
    record ``source``, substituted by the pairs ``stretch``) and s(0) = 0 to the position s(S0):
    four steps numbered from ``first``."""
    return (
        Step(
            sp.Eq(lambda_, gamma),
            "pure growth: the geometric stretch is the growth stretch, λ = γ",
            premise=True,
        ),
        Step(
            sp.Eq(sp.Derivative(s_of(S0), S0), value),
            "in (1.1): ∂s/∂S0 = λ = γ, uniform in S0",
            using=((sp.Derivative(s_of(S0), S0), lambda_), (lambda_, gamma), *stretch),
            by=("1.1", first, source),
        ),
        Step(sp.Eq(s_of(0), 0, evaluate=False), "the end S0 = 0 stays at s = 0", premise=True),
        Step(
            sp.Eq(s_of(S0), value * S0),
            "integrate from s(0) = 0: the current position",
            ode=(sp.Eq(sp.Derivative(s_of(S0), S0), value), {s_of(0): 0}),
            using=((s_of(0), sp.Integer(0)),),
            by=(first + 1, first + 2),
        ),
    )


@chapter.register("1.3")
def pure_growth_law() -> Derivation:
    """The constitutive law of pure growth, ∂γ/∂t = G(γ, s, S0) (1.3)."""
    law = sp.Eq(sp.Derivative(gamma_of(t), t), G_of(gamma, s, S0))
    return Derivation(
        title="Pure growth: the growth law",
        section="1.2.2",
        assumptions=(
            "Pure growth has no elastic response: λ = γ with γ = ∂S/∂S0.",
            "γ > 1 is growth, γ < 1 shrinking or resorption.",
        ),
        steps=(Step(law, "a constitutive law for the growth stretch", premise=True),),
        result=law,
        printed=law,
        verdict="definition",
    )


@chapter.register("1.3a")
def uniform_growth_stretch() -> Derivation:
    """Uniform growth G = 1: γ(t) = 1 + t with γ(0) = 1 (1.3a)."""
    steps, solution = _pure_growth_steps(
        sp.Integer(1), "uniform growth: G = 1", "solve (1.3), ∂γ/∂t = G = 1, with γ(0) = 1"
    )
    return Derivation(
        title="Uniform growth: growth stretch",
        section="1.2.2",
        assumptions=("Uniform growth G = 1.", "The initial configuration is the reference: γ(0) = 1."),
        steps=steps,
        result=sp.Eq(gamma, solution),
        printed=sp.Eq(gamma, t),
        verdict="erratum",
        note="The chapter prints γ = t, which has γ(0) = 0: a rod of zero length at t = 0, not the "
        "initial reference configuration (γ(0) = 1, as the chapter itself requires for (1.4)). "
        "Corrected: γ = 1 + t, as the chapter uses for the same uniform growth in (1.18). γ = t "
        "holds only asymptotically, for t ≫ 1.",
        parameters=(P_t,),
        checks=(
            _check("SciPy ODE integration of ∂γ/∂t = 1, γ(0) = 1", _run_uniform_growth, {"T": (0.1, 10.0)}),
        ),
    )


@chapter.register("1.3b")
def uniform_growth_position() -> Derivation:
    """Uniform growth: s(S0, t) = S0 (1 + t) and l(t) = L0 (1 + t) (1.3b)."""
    return Derivation(
        title="Uniform growth: current position",
        section="1.2.2",
        assumptions=("Uniform growth G = 1, γ(0) = 1.", "Pure growth: ∂s/∂S0 = λ = γ, s(0, t) = 0."),
        steps=_position_steps(1, 1 + t, "1.3a", ((gamma, 1 + t),)),
        result=sp.Eq(s, S0 * (1 + t)),
        printed=sp.Eq(s, S0 * t),
        verdict="erratum",
        note="Follows the erratum of (1.3a): the chapter prints s = S0 t (zero length at t = 0). "
        "Corrected: s = S0(1 + t), and the rod length l(t) = L0(1 + t).",
        parameters=(P_t, P_S0),
        checks=(
            _check(
                "SciPy ODE integration of ∂γ/∂t = 1, then quad of ∂s/∂S0 = γ",
                _run_uniform_position,
                {"T": (0.1, 10.0), "L0": (0.1, 10.0)},
            ),
        ),
    )


@chapter.register("1.3c")
def exponential_growth_position() -> Derivation:
    """Exponential growth G = kγ: s(S0, t) = S0 e^{kt} (1.3c)."""
    steps, _ = _pure_growth_steps(
        k * gamma, "exponential growth: G = kγ", "solve (1.3), ∂γ/∂t = kγ, with γ(0) = 1"
    )
    return Derivation(
        title="Exponential growth: current position",
        section="1.2.2",
        assumptions=("Exponential growth G = kγ, k > 0, γ(0) = 1.", "∂s/∂S0 = γ, s(0, t) = 0."),
        steps=(
            *steps,
            *_position_steps(4, sp.exp(k * t), 3, ((gamma, gamma_of(t)), (gamma_of(t), sp.exp(k * t)))),
        ),
        result=sp.Eq(s, S0 * sp.exp(k * t)),
        printed=sp.Eq(s, S0 * sp.exp(k * t)),
        verdict="agrees",
        parameters=(P_t, P_k, P_S0),
        checks=(
            _check(
                "SciPy ODE integration of ∂γ/∂t = kγ, then quad of ∂s/∂S0 = γ",
                _run_exponential_position,
                _GROWTH_SPACE,
            ),
        ),
    )


@chapter.register("1.3d")
def exponential_growth_length() -> Derivation:
    """Exponential growth: the rod length l(t) = L0 e^{kt} (1.3d)."""
    return Derivation(
        title="Exponential growth: rod length",
        section="1.2.2",
        assumptions=("As for (1.3c).",),
        steps=(
            Step(sp.Eq(l, s_of(L0)), "the length is the position of the end S0 = L0", premise=True),
            Step(sp.Eq(s_of(L0), sp.Subs(s_of(S0), S0, L0)), "the position s(S0) at S0 = L0", op="identity"),
            Step(
                sp.Eq(l, L0 * sp.exp(k * t)),
                "the current position (1.3c) at the end",
                using=(
                    (l, s_of(L0)),
                    (s_of(L0), sp.Subs(s_of(S0), S0, L0)),
                    (s_of(S0), S0 * sp.exp(k * t)),
                ),
                by=(1, 2, "1.3c"),
            ),
        ),
        result=sp.Eq(l, L0 * sp.exp(k * t)),
        printed=sp.Eq(l_of(t), L0 * sp.exp(k * t)),
        verdict="agrees",
        agreement=lambda result, printed: (
            printed.lhs == l_of(t) and sp.simplify(result.rhs - printed.rhs) == 0
        ),
        parameters=(P_t, P_k, P_L0),
        checks=(
            _check(
                "SciPy ODE integration of ∂γ/∂t = kγ, then quad over the rod",
                _run_exponential_position,
                _GROWTH_SPACE,
            ),
            _check(
                "mpmath odefun (Taylor) of ∂γ/∂t = kγ and mpmath quad over the rod, 30 digits",
                _run_exponential_mpmath,
                {"k": (0.05, 2.0), "T": (0.1, 2.0), "L0": (0.1, 10.0)},
                tolerance=1e-25,
                precision="mpmath",
                draws=2,
            ),
        ),
    )


# ----------------------------------------------------------------------------- tip growth (1.4)


def _zone_overlap(lengths: np.ndarray, zone: float) -> np.ndarray:
    """Current length of each material cell inside the growth zone 0 < s < a.

    The cells are ordered from s = 0, so the part of a cell inside the zone is a prefix of it
    whatever its internal distribution of γ: this length is exact for a cell of any size.
    """
    left = np.concatenate(([0.0], np.cumsum(lengths)[:-1]))
    return np.clip(zone - left, 0.0, lengths)


def _tip_continuum(L0_: float, zone: float, rate: float, times: np.ndarray, cells: int = 48) -> np.ndarray:
    """Rod length l(t) of the moving-interface problem (1.4), ∂s/∂S0 = γ, by the method of lines.

    Lagrangian cells of S0; a cell's current length c_j = ∫ γ dS0 obeys dc_j/dt = ∫ ∂tγ dS0 =
    k × (its current length inside the zone). Integrated with solve_ivp (DOP853), the phase switch
    at l = a located by an event.
    """
    start = np.full(cells, L0_ / cells)
    end = float(times[-1])

    def outgrows(_: float, c: np.ndarray) -> float:
        return float(c.sum()) - zone

    outgrows.terminal = True  # type: ignore[attr-defined]
    options = {"rtol": 1e-12, "atol": 1e-15 * L0_, "dense_output": True}

    def rhs(_: float, c: np.ndarray) -> np.ndarray:
        return rate * _zone_overlap(c, zone)

    def inside(_: float, c: np.ndarray) -> np.ndarray:
        return rate * c  # the whole rod lies in the zone while l < a

    # The rate of l has a kink where the rod outgrows the zone (l = a): while l < a integrate the
    # smooth law of that phase and stop at l = a by an event, then restart with the zone overlap,
    # so that no step's stages straddle the kink (DOP853 lost some 1e-8 across it, unflagged).
    first = _solve_ivp(
        inside if L0_ < zone else rhs, (0.0, end), start, events=outgrows if L0_ < zone else None, **options
    )
    if first.status == 1 and first.t_events[0].size:
        switch = float(first.t_events[0][0])
        second = _solve_ivp(rhs, (switch, max(end, switch)), first.y_events[0][0], **options)
        return np.array([(first.sol(x) if x <= switch else second.sol(x)).sum() for x in times])
    return first.sol(times).sum(axis=0)


def _zone_increment(rate: float, step: float) -> float:
    """γ(Δt) − 1 for ∂γ/∂t = kγ, γ(0) = 1: the local law (1.4) solved over one step (solve_ivp)."""
    solution = _solve_ivp(lambda _, h: rate * (1.0 + h), (0.0, step), [0.0], rtol=1e-13, atol=1e-20)
    return float(solution.y[0, -1])


def _tip_stepping(
    L0_: float, zone: float, rate: float, step: float, steps: int, cells: int = 48
) -> np.ndarray:
    """The chapter's discrete process: at each step, the material in the zone grows by γ(Δt).

    Returns the rod lengths l_0, …, l_n at the step times.
    """
    lengths = np.full(cells, L0_ / cells)
    increment = _zone_increment(rate, step)
    out = [lengths.sum()]
    for _ in range(steps):
        lengths = lengths + _zone_overlap(lengths, zone) * increment
        out.append(lengths.sum())
    return np.array(out)


_TIP_SPACE = {"a": (0.1, 5.0), "k": (0.1, 3.0), "L0_over_a": (1.0, 4.0), "kdt": (1e-3, 0.5)}


def _run_step_stretch(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    step = p["kdt"] / p["k"]
    before = _zone_overlap(np.full(48, p["L0_over_a"] * p["a"] / 48), p["a"])
    after = before * (1.0 + _zone_increment(p["k"], step))
    return d.twin(k=p["k"], dt=step), np.array([after.sum() / before.sum()])


def _run_step_extension(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    step = p["kdt"] / p["k"]
    lengths = _tip_stepping(p["L0_over_a"] * p["a"], p["a"], p["k"], step, 12)
    return d.twin(a=p["a"], k=p["k"], dt=step), np.diff(lengths)


def _run_tip_rate(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    L0_ = p["L0_over_a"] * p["a"]
    times = np.linspace(0.0, 3.0 / p["k"], 9)
    reference = _tip_continuum(L0_, p["a"], p["k"], times)
    return L0_ + d.twin(a=p["a"], k=p["k"]) * times, reference


_RICHARDSON = (512, 1024, 2048)


def _stepping_at(p: Mapping[str, float], steps: int) -> float:
    horizon = 2.0 / p["k"]
    return float(_tip_stepping(p["L0_over_a"] * p["a"], p["a"], p["k"], horizon / steps, steps)[-1])


def _run_tip_limit(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    coarse, middle, fine = (_stepping_at(p, n) for n in _RICHARDSON)
    first = (2 * middle - coarse, 2 * fine - middle)  # cancels the O(Δt) error
    extrapolated = (4 * first[1] - first[0]) / 3  # cancels the O(Δt²) error
    horizon = 2.0 / p["k"]
    closed = p["L0_over_a"] * p["a"] + d.twin(a=p["a"], k=p["k"]) * horizon
    return closed, extrapolated


def _tip_convergence_table(d: Derivation, p: Mapping[str, float]) -> str:
    horizon = 2.0 / p["k"]
    closed = p["L0_over_a"] * p["a"] + d.twin(a=p["a"], k=p["k"]) * horizon
    rows = [
        f"a = {p['a']:.4g}, k = {p['k']:.4g}, L0 = {p['L0_over_a'] * p['a']:.4g}, T = {horizon:.4g}",
        "steps      dt          l_discrete(T)      rel. error vs l(T) = L0 + k a T    order",
    ]
    previous = None
    for steps in (16, 32, 64, 128, 256, 512):
        length = _stepping_at(p, steps)
        error = abs(length - closed) / closed
        order = "" if previous is None else f"{math.log2(previous / error):6.3f}"
        rows.append(f"{steps:5d}  {horizon / steps:10.4e}  {length:17.12f}  {error:14.4e}      {order}")
        previous = error
    return "\n".join(rows)


@chapter.register("1.4")
def tip_growth_law() -> Derivation:
    """Exponentially growing zone: ∂γ/∂t = kγ on 0 < s < a, 0 on a < s < l (1.4)."""
    law = sp.Eq(
        sp.Derivative(gamma_of(t), t),
        sp.Piecewise((k * gamma_of(t), (s > 0) & (s < a)), (0, (s > a) & (s < l))),
    )
    return Derivation(
        title="Tip growth: the growth law",
        section="1.2.2",
        assumptions=("Growth only in a zone of current length a; ∂s/∂S0 = γ; s(S0, 0) = S0, γ(0) = 1.",),
        steps=(Step(law, "exponential growth restricted to the zone", premise=True),),
        result=law,
        printed=law,
        verdict="definition",
        note="The text says growth occurs 'towards the tip' while the formula puts the zone at "
        "0 < s < a; both describe a zone of current length a at one end of the rod (s measured "
        "from that end), and the length law (1.5b) is the same for either end. The zone is a "
        "moving interface in the material coordinate S0.",
    )


@chapter.register("1.5")
def tip_step_stretch() -> Derivation:
    """Per-step stretch of the growth zone, ∂s_{i+1}/∂s_i = e^{kΔt} (1.5)."""
    ratio = gamma_i / gamma_prev
    return Derivation(
        title="Tip growth: stretch of the zone in one time step",
        section="1.2.2",
        assumptions=(
            "The discrete process: at time t_i the zone's material has grown by γ_i = e^{k t_i}.",
            "Uniform steps: t_i − t_{i−1} = Δt.",
        ),
        steps=(
            Step(sp.Eq(gamma_i, sp.exp(k * t_i)), "growth at step i", premise=True),
            Step(sp.Eq(gamma_prev, sp.exp(k * t_prev)), "growth at step i − 1", premise=True),
            Step(
                sp.Eq(gamma_i, step_stretch * gamma_prev),
                "chain rule: ∂s_{i+1}/∂S0 = (∂s_{i+1}/∂s_i)(∂s_i/∂S0) (1.5)",
                premise=True,
            ),
            Step(sp.Eq(dt, t_i - t_prev), "uniform steps: Δt = tᵢ − tᵢ₋₁", premise=True),
            Step(
                sp.Eq(step_stretch, ratio),
                "solve for the stretch of one step",
                solves=sp.Eq(gamma_i, step_stretch * gamma_prev),
                by=(3,),
            ),
            Step(
                sp.Eq(step_stretch, sp.exp(k * dt)),
                "substitute γᵢ, γᵢ₋₁ and tᵢ = tᵢ₋₁ + Δt",
                using=(
                    (step_stretch, ratio),
                    (gamma_i, sp.exp(k * t_i)),
                    (gamma_prev, sp.exp(k * t_prev)),
                    (t_i, t_prev + dt),
                ),
                by=(5, 1, 2, 4),
            ),
        ),
        result=sp.Eq(step_stretch, sp.exp(k * dt)),
        printed=sp.Eq(step_stretch, sp.exp(k * dt)),
        verdict="agrees",
        note="The extraction scrambles the subscripts (∂s∂si+1 for ∂s_{i+1}/∂s_i). As printed, "
        "γ_i = ∂s_{i+1}/∂S0 pairs configuration s_{i+1} with growth γ_i, so ∂s_i/∂S0 = "
        "e^{k t_{i−1}}: consistent, and the ratio is e^{k(t_i − t_{i−1})} = e^{kΔt}.",
        parameters=(P_k, P_dt),
        checks=(
            _check(
                "Lagrangian cells: zone material grown over one step by SciPy ODE integration of ∂γ/∂t = kγ",
                _run_step_stretch,
                _TIP_SPACE,
                tolerance=1e-11,
            ),
        ),
    )


@chapter.register("1.5a")
def tip_step_extension() -> Derivation:
    """Per-step extension Δl = a(e^{kΔt} − 1), the same at every step (1.5a)."""
    extension = a * (sp.exp(k * dt) - 1)
    return Derivation(
        title="Tip growth: extension of the rod in one time step",
        section="1.2.2",
        assumptions=("The discrete process of (1.5), with the rod longer than the zone: l ≥ a.",),
        steps=(
            Step(
                sp.Eq(dl, a * step_stretch - a),
                "the zone 0 < s_i < a becomes a ∂sᵢ₊₁/∂sᵢ long; the rest is unchanged",
                premise=True,
            ),
            Step(
                sp.Eq(dl, extension),
                "substitute the stretch (1.5): no tᵢ in it, the same extension at every step",
                using=((dl, a * step_stretch - a), (step_stretch, sp.exp(k * dt))),
                by=(1, "1.5"),
            ),
        ),
        result=sp.Eq(dl, extension),
        printed=sp.Eq(dl, a * (sp.exp(k * dt) - 1)),
        verdict="agrees",
        note="Holds once the rod is longer than the zone (l ≥ a); before, the whole rod is in the "
        "zone and grows by the factor e^{kΔt}.",
        parameters=(P_a, P_k, P_dt),
        checks=(
            _check(
                "Lagrangian cell simulation of the discrete process, 12 steps",
                _run_step_extension,
                _TIP_SPACE,
                tolerance=1e-10,
            ),
        ),
    )


@chapter.register("1.5b")
def tip_extension_law() -> Derivation:
    """Continuum extension rate dl/dt = k a: linear growth of the rod (1.5b)."""
    rate = sp.Limit(dl / dt, dt, 0)
    return Derivation(
        title="Tip growth: the rod grows linearly, dl/dt = k a",
        section="1.2.2",
        assumptions=("Tip growth (1.4) with ∂s/∂S0 = γ, and l ≥ a.",),
        steps=(
            Step(sp.Eq(l_dot, rate), "the rate of extension: l̇ = lim Δl/Δt as Δt → 0", premise=True),
            Step(
                sp.Eq(l_dot, k * a),
                "the extension per step (1.5a) over Δt as Δt → 0: the same rate at every instant",
                using=((l_dot, rate), (dl, a * (sp.exp(k * dt) - 1))),
                by=(1, "1.5a"),
                op="limit",
            ),
        ),
        result=sp.Eq(l_dot, k * a),
        printed=sp.Eq(l_dot, k * a),
        verdict="agrees",
        note="The chapter's claim: 'even though the tip is growing exponentially, the length of "
        "the rod is only increasing linearly'. True once the rod is longer than the zone (l ≥ a); "
        "before, the whole rod grows exponentially: the length across both phases is (1.5c).",
        parameters=(P_a, P_k),
        checks=(
            _check(
                "method of lines on Lagrangian cells for (1.4) with ∂s/∂S0 = γ (SciPy ODE integration)",
                _run_tip_rate,
                _TIP_SPACE,
            ),
            _check(
                "discrete process (1.5) as Δt → 0: Richardson extrapolation of 512/1024/2048 steps",
                _run_tip_limit,
                _TIP_SPACE,
                draws=2,
                details=_tip_convergence_table,
            ),
        ),
    )


def _tip_length_closed_form() -> sp.Piecewise:
    crossing = sp.log(a / L0) / k
    return sp.Piecewise(
        (L0 * sp.exp(k * t), L0 * sp.exp(k * t) <= a),
        (sp.Max(L0, a) + k * a * (t - sp.Max(0, crossing)), True),
    )


def _run_tip_length(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    L0_ = p["L0_over_a"] * p["a"]
    times = np.linspace(0.0, p["kT"] / p["k"], 13)
    reference = _tip_continuum(L0_, p["a"], p["k"], times)
    return d.twin(t=times, L0=L0_, a=p["a"], k=p["k"]), reference


#: the rod length in the exponential phase (l₁) and in the linear phase (l₂), and the time t_s at
#: which the linear phase starts (the end of the exponential one)


@chapter.register("1.5c")
def tip_length_both_phases() -> Derivation:
    """Rod length under tip growth across both phases: exponential, then linear at k a (1.5c)."""
    start = sp.Max(L0, a)  # the length at which the linear phase starts
    linear = start + k * a * (t - _T_S)
    return Derivation(
        title="Tip growth: the rod length, exponential then linear",
        section="1.2.2",
        assumptions=(
            "Tip growth (1.4) with ∂s/∂S0 = γ, s(0, t) = 0, s(S0, 0) = S0, γ(0) = 1.",
            "The rod may start shorter than the zone (L0 < a) or longer (L0 ≥ a).",
        ),
        steps=(
            Step(
                sp.Eq(l, sp.Piecewise((_L_EXP(t), _L_EXP(t) <= a), (_L_LIN(t), True))),
                "(1.4): the rod grows as l₁ while it lies in the zone (l ≤ a), then as l₂",
                premise=True,
            ),
            Step(
                sp.Eq(sp.Derivative(_L_EXP(t), t), k * _L_EXP(t)),
                "while l ≤ a all of the rod is in the zone and grows at the rate k (1.4)",
                premise=True,
            ),
            Step(sp.Eq(_L_EXP(0), L0), "the initial length", premise=True),
            Step(
                sp.Eq(_L_EXP(t), L0 * sp.exp(k * t)),
                "solve dl₁/dt = k l₁ from l₁(0) = L0",
                ode=(sp.Eq(sp.Derivative(_L_EXP(t), t), k * _L_EXP(t)), {_L_EXP(0): L0}),
                using=((_L_EXP(0), L0),),
                by=(2, 3),
            ),
            Step(
                sp.Eq(_L_EXP(_T_S), start),
                "l₂ takes over at t₁, when l₁ reaches the zone's length a, or at once (t₁ = 0) if L0 ≥ a",
                premise=True,
            ),
            Step(sp.Eq(_L_EXP(_T_S), sp.Subs(_L_EXP(t), t, _T_S)), "l₁ at t = t₁", op="identity"),
            Step(
                sp.Eq(_L_EXP(_T_S), L0 * sp.exp(k * _T_S)),
                "the exponential phase at t₁",
                using=((_L_EXP(_T_S), sp.Subs(_L_EXP(t), t, _T_S)), (_L_EXP(t), L0 * sp.exp(k * t))),
                by=(6, 4),
            ),
            Step(
                sp.Eq(_T_S, sp.Max(0, sp.log(a / L0) / k)),
                "solve L0 e^(k t₁) = max(L0, a): t₁ = max(0, tₐ), tₐ = ln(a/L0)/k",
                solves=sp.Eq(L0 * sp.exp(k * _T_S), start),
                using=((_L_EXP(_T_S), L0 * sp.exp(k * _T_S)),),
                by=(5, 7),
            ),
            Step(
                sp.Eq(_L_LIN(_T_S), _L_EXP(_T_S)),
                "the length is continuous where l₂ takes over",
                premise=True,
            ),
            Step(sp.Eq(l_dot, sp.Derivative(_L_LIN(t), t)), "the rate l̇ = dl₂/dt after t₁", premise=True),
            Step(
                sp.Eq(_L_LIN(t), linear),
                "afterwards l̇ = k a (1.5b) from l₂(t₁) = max(L0, a): linear growth",
                ode=(sp.Eq(sp.Derivative(_L_LIN(t), t), k * a), {_L_LIN(_T_S): start}),
                using=(
                    (l_dot, sp.Derivative(_L_LIN(t), t)),
                    (_L_LIN(_T_S), _L_EXP(_T_S)),
                    (_L_EXP(_T_S), start),
                ),
                by=("1.5b", 10, 9, 5),
            ),
            Step(
                sp.Eq(l, _tip_length_closed_form()),
                "both phases in one formula: exponential while l ≤ a, then linear at the rate k a",
                using=(
                    (l, sp.Piecewise((_L_EXP(t), _L_EXP(t) <= a), (_L_LIN(t), True))),
                    (_L_EXP(t), L0 * sp.exp(k * t)),
                    (_L_LIN(t), linear),
                    (_T_S, sp.Max(0, sp.log(a / L0) / k)),
                ),
                by=(1, 4, 11, 8),
            ),
        ),
        result=sp.Eq(l, _tip_length_closed_form()),
        printed=None,
        verdict="derived",
        note="Not printed in the chapter, which states only the linear phase (1.5b): the closed "
        "form across both phases is derived here, for use as a reference solution. Its linear "
        "branch grows at the chapter's rate k a.",
        parameters=(P_t, P_L0, P_a, P_k),
        checks=(
            _check(
                "method of lines on Lagrangian cells for (1.4) with ∂s/∂S0 = γ (SciPy ODE integration)",
                _run_tip_length,
                {"a": (0.1, 5.0), "k": (0.1, 3.0), "L0_over_a": (0.05, 4.0), "kT": (0.1, 6.0)},
                extra=(
                    {"a": 1.0, "k": 1.0, "L0_over_a": 0.2, "kT": 4.0},
                    {"a": 2.0, "k": 0.5, "L0_over_a": 1.0, "kT": 3.0},
                    {"a": 1.5, "k": 0.7, "L0_over_a": 0.3, "kT": 3.0},
                ),
            ),
        ),
    )


def tip_length(t: ArrayLike, L0: ArrayLike, a: ArrayLike, k: ArrayLike) -> Any:
    """Length l(t) of a rod growing in a zone of length a, across both phases (1.5c).

    Parameters
    ----------
    t : float or array
        Time, t >= 0.
    L0 : float or array
        Initial length, L0 > 0 (shorter or longer than the zone).
    a : float or array
        Current length of the growth zone, a > 0.
    k : float or array
        Exponential growth rate in the zone, k > 0.

    Returns
    -------
    float or ndarray
        l = L0 e^{kt} while l <= a, then growth at the constant rate k a (1.5b).
    """
    return chapter["1.5c"].twin(t=t, L0=L0, a=a, k=k)


def tip_extension_rate(a: ArrayLike, k: ArrayLike) -> Any:
    """Rate of extension dl/dt = k a of a rod with a growing zone of length a (1.5b).

    Parameters
    ----------
    a : float or array
        Current length of the growth zone, a > 0.
    k : float or array
        Exponential growth rate in the zone, k > 0.

    Returns
    -------
    float or ndarray
        dl/dt, valid once the rod is longer than the zone (l >= a); before, l = L0 e^{kt}.
    """
    return chapter["1.5b"].twin(a=a, k=k)
