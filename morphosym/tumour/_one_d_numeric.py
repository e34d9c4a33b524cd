"""§1.2.3, the 1D tumour's numerics: the independent checks of the records in
:mod:`~morphosym.tumour.one_d` (numeric BVPs, quadrature, the quasi-static front integrated with its
phase switch as an event) and the public functions that evaluate the front, re-exported there."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import mpmath
import numpy as np

from .._derivation import Derivation, chapter
from .._numeric import ArrayLike, call_as
from .._numeric import solve_ivp_strict as _solve_ivp
from . import _nutrient
from ._common import P_a, P_l0, _bvp_line, _line_state


# ===================================================================== the checks' runners and sample spaces
def _run_local_law(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    kappa_ = mpmath.mpf(p["kappa"])
    c1, c2, where = mpmath.mpf(p["c1"]), mpmath.mpf(p["c2"]), mpmath.mpf(p["S0"])

    def growth(X: Any) -> Any:
        return 1 + c1 * X**2

    def stretch(X: Any) -> Any:
        return 1 + c2 * mpmath.sin(X)

    def nutrient(y: Any) -> Any:
        return mpmath.exp(-y / 2) * (1 + y)

    def position(X: Any) -> Any:
        return mpmath.quad(lambda z: stretch(z) * growth(z), [0, X])

    # (1.6): the rate of S at S0 is κ ∫_0^{s(S0)} u; its S0-derivative is the rate of γ
    reference = mpmath.diff(lambda X: kappa_ * mpmath.quad(nutrient, [0, position(X)]), where)
    closed = d.twin.mp(kappa=kappa_, alpha=stretch(where), gamma=growth(where), u=nutrient(position(where)))
    return [closed], [reference]


def _run_phase1_profile(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    D_, u0_ = p["D"], p["u0"]
    a_ = p["a"]
    Q_ = 2 * D_ * u0_ / a_**2
    length = p["l_over_a"] * a_
    where = np.linspace(0.0, 1.5 * length, 13)
    profile = _bvp_line(length, D_, Q_, u0_, necrotic=False)
    return d.twin(s=where, l=length, a=a_, u0=u0_), profile(where)


_LINE_SPACE = {"D": (0.1, 5.0), "u0": (0.1, 5.0), "a": (0.2, 5.0)}


def _run_permeation(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    D_, Q_, u0_ = p["D"], p["Q"], p["u0"]

    def centre(length: float) -> float:
        return float(_nutrient.line_nutrient(length, D_, Q_, u0_, phase=1).values[-1])

    high = 1.0
    while centre(high) > 0:
        high *= 2.0
    return d.twin(D=D_, Q=Q_, u0=u0_), _nutrient._root(centre, 1e-12 * high, high)


def _run_velocity1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    from scipy.integrate import quad

    length = p["l_over_a"] * p["a"]
    state = _line_state(length, p, phase=1)
    where = p["S_over_l"] * length * np.linspace(0.2, 1.0, 5)
    reference = [p["kappa"] * quad(state, 0.0, w, epsabs=0, epsrel=1e-13)[0] for w in where]
    return d.twin(S=where, l=length, a=p["a"], kappa=p["kappa"], u0=p["u0"]), reference


_FRONT_SPACE = {"a": (0.2, 5.0), "kappa": (0.1, 3.0), "u0": (0.1, 3.0)}


def _run_front1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    lengths = p["a"] * np.linspace(0.05, p["l_over_a"], 6)
    reference = [p["kappa"] * _line_state(x_, p, phase=1).intake for x_ in lengths]
    return d.twin(l=lengths, a=p["a"], kappa=p["kappa"], u0=p["u0"]), reference


def _front_simulation(
    p: Mapping[str, float], t_end: float | None = None
) -> tuple[float, Callable[[Any], Any]]:
    """The quasi-static front: l̇ = κ ∫_0^l u with u from the numeric nutrient BVP at every instant;
    Phase 1 until the event l = a, Phase 2 after. Returns the event time and l(t)."""
    a_, rate = p["a"], p["kappa"]
    start = p["l0_over_a"] * a_

    def phase1(_: float, y: np.ndarray) -> list[float]:
        return [rate * _line_state(float(y[0]), p, phase=1).intake]

    def phase2(_: float, y: np.ndarray) -> list[float]:
        return [rate * _line_state(float(y[0]), p, phase=2).intake]

    def reaches(_: float, y: np.ndarray) -> float:
        return float(y[0]) - a_

    reaches.terminal = True  # type: ignore[attr-defined]
    first = _solve_ivp(phase1, (0.0, 1e6), [start], events=reaches, dense_output=True)
    switch = float(first.t_events[0][0])
    end = switch + 1.0 if t_end is None else max(t_end, switch)
    second = _solve_ivp(phase2, (switch, end), [a_], dense_output=True)

    def front(time: Any) -> Any:
        time = np.asarray(time, dtype=float)
        return np.where(
            time <= switch, first.sol(np.minimum(time, switch))[0], second.sol(np.maximum(time, switch))[0]
        )

    return switch, front


def _run_solution1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    switch, front = _front_simulation(p)
    times = switch * np.linspace(0.0, 0.999, 9)  # inside Phase 1 whatever the event's round-off
    return d.twin(t=times, l0=p["l0_over_a"] * p["a"], a=p["a"], kappa=p["kappa"], u0=p["u0"]), front(times)


_START_SPACE = {**_FRONT_SPACE, "l0_over_a": (0.02, 0.95)}


def _run_exponential(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    _, front = _front_simulation(p)
    times = np.log(10.0) / (p["kappa"] * p["u0"]) * np.linspace(0.0, 1.0, 7)  # grows tenfold
    closed = d.twin(t=times, l0=p["l0_over_a"] * p["a"], kappa=p["kappa"], u0=p["u0"])
    return closed, front(times)


def _run_phase2_profile(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    D_, u0_, a_ = p["D"], p["u0"], p["a"]
    Q_ = 2 * D_ * u0_ / a_**2
    length = p["l_over_a"] * a_
    where = np.linspace(0.0, 1.3 * length, 14)
    profile = _bvp_line(length, D_, Q_, u0_, necrotic=True)
    return d.twin(x=where, l=length, a=a_, u0=u0_), profile(where)


def _run_profiles_meet(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    D_, u0_, a_ = p["D"], p["u0"], p["a"]
    Q_ = 2 * D_ * u0_ / a_**2
    where = np.linspace(0.0, 1.2 * a_, 13)
    first = _bvp_line(a_, D_, Q_, u0_, necrotic=False)(where)
    second = _bvp_line(a_, D_, Q_, u0_, necrotic=True)(where)
    closed = d.twin(s=where, a=a_, u0=u0_)
    return np.concatenate((closed, closed)), np.concatenate((first, second))


def _run_front2(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    lengths = p["a"] * np.linspace(1.0 + 1e-6, p["l_over_a"], 5)
    reference = [p["kappa"] * _line_state(x_, p, phase=2).intake for x_ in lengths]
    return d.twin(a=p["a"], kappa=p["kappa"], u0=p["u0"]) * np.ones(lengths.size), reference


def _run_solution2(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    def phase2(_: float, y: np.ndarray) -> list[float]:
        return [p["kappa"] * _line_state(float(y[0]), p, phase=2).intake]

    times = p["t_cr"] + np.linspace(0.0, p["T"], 7)
    numeric = _solve_ivp(phase2, (times[0], times[-1]), [p["a"]], t_eval=times)
    return d.twin(t=times, t_cr=p["t_cr"], a=p["a"], kappa=p["kappa"], u0=p["u0"]), numeric.y[0]


def _run_crossover(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    switch, _ = _front_simulation(p)
    return d.twin(l0=p["l0_over_a"] * p["a"], a=p["a"], kappa=p["kappa"], u0=p["u0"]), switch


def _run_front_both(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    switch, front = _front_simulation(p, t_end=None)
    times = np.linspace(0.0, switch + 1.0, 13)
    closed = d.twin(t=times, l0=p["l0_over_a"] * p["a"], a=p["a"], kappa=p["kappa"], u0=p["u0"])
    return closed, front(times)


def _run_speed_at_crossover(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    a_ = p["a"]
    below = p["kappa"] * _line_state(a_, p, phase=1).intake
    above = p["kappa"] * _line_state(a_ * (1 + 1e-12), p, phase=2).intake
    closed = d.twin(a=a_, kappa=p["kappa"], u0=p["u0"])
    return [closed, closed], [below, above]


# ===================================================================== public functions
_PUBLIC = {"kappa_u0": "kappa"}  # the results depend on κ and u0 through κ u0 only: u0 = 1
_MEANINGS = {"kappa_u0": "growth rate kappa*u0 > 0"}


def _phase1_start(l0: ArrayLike, a: ArrayLike) -> None:
    start, length = P_l0.validate(l0), P_a.validate(a)
    bad = np.broadcast_to(start >= length, np.broadcast_shapes(start.shape, length.shape))
    if np.any(bad):
        first = np.unravel_index(np.argmax(bad), bad.shape) if bad.ndim else ()
        got_l0 = float(np.broadcast_to(start, bad.shape)[first])
        got_a = float(np.broadcast_to(length, bad.shape)[first])
        raise ValueError(
            f"parameter 'l0' must be less than 'a': Phase 1 starts below the permeation length "
            f"(for l0 >= a the front is linear from the start, (1.14)); got l0={got_l0!r}, a={got_a!r}"
        )


def front_1d(t: ArrayLike, l0: ArrayLike, a: ArrayLike, kappa_u0: ArrayLike) -> Any:
    """Front l(t) of the 1D tumour across both phases, from l(0) = l0 < a (1.14b).

    Parameters
    ----------
    t : float or array
        Time, t >= 0.
    l0 : float or array
        Initial front position, 0 < l0 < a.
    a : float or array
        Permeation length √(2 D u0/Q) > 0.
    kappa_u0 : float or array
        Growth rate κ u0 > 0 (the results depend on κ and u0 through their product only).

    Returns
    -------
    float or ndarray
        (1.11a) until t_cr (1.14a), then a + κ u0 a (t − t_cr)/3 (1.14).

    Raises
    ------
    ValueError
        For l0 >= a (no Phase 1), a non-positive or non-finite parameter, or t < 0.
    """
    _phase1_start(l0, a)
    return call_as(chapter["1.14b"].twin, _PUBLIC, {"u0": 1.0}, _MEANINGS, t=t, l0=l0, a=a, kappa_u0=kappa_u0)


def crossover_time(l0: ArrayLike, a: ArrayLike, kappa_u0: ArrayLike) -> Any:
    """Crossover time t_cr = ln((3a² − 2 l0²)/l0²)/(2 κ u0), when the front reaches a (1.14a).

    Parameters
    ----------
    l0 : float or array
        Initial front position, 0 < l0 < a.
    a : float or array
        Permeation length > 0.
    kappa_u0 : float or array
        Growth rate κ u0 > 0.

    Returns
    -------
    float or ndarray
        t_cr >= 0.
    """
    _phase1_start(l0, a)
    return call_as(chapter["1.14a"].twin, _PUBLIC, {"u0": 1.0}, _MEANINGS, l0=l0, a=a, kappa_u0=kappa_u0)


def timescale_study(
    ratios: tuple[float, ...] = (0.1, 0.03, 0.01, 0.003), l0: float = 0.5, cells: int = 80
) -> list[tuple[float, float]]:
    """Error of the full problem (1.8) with growth against the quasi-static front, per ratio ε (1.14b).

    Parameters
    ----------
    ratios : tuple of float
        ε = κ u0 a²/D, the diffusion time over the growth time; the quasi-static limit is ε → 0.
    l0 : float
        Initial front, in units of a (0 < l0 < 1).
    cells : int
        Lagrangian cells of the method of lines (graded towards the front).

    Returns
    -------
    list of (ε, error)
        The largest relative difference of l(t) over [0, t_cr + 3] (units a and 1/(κu0)).
    """
    switch = float(crossover_time(l0, 1.0, 1.0))
    times = np.linspace(0.0, switch + 3.0, 9)
    closed = front_1d(times, l0, 1.0, 1.0)
    rows = []
    for ratio in ratios:
        solution = _nutrient.full_problem(l0, ratio, float(times[-1]), times, cells=cells)
        rows.append((ratio, float(np.max(np.abs(solution.front / closed - 1.0)))))
    return rows
