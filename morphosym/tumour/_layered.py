"""The layered tumour between walls (§1.2.5, Fig 1.5), solved: ``layered()`` integrates (1.26)-(1.27), then
(1.29)-(1.31), for any increasing material law α(n), with the phase switch as an event.

The public simulator of the records in :mod:`.between_walls`; those records check it against an
independent dimensional model built from (1.22).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from .._derivation import chapter
from .._numeric import ArrayLike, Parameter, lambdified
from .._numeric import solve_ivp_strict as _solve_ivp
from ..symbols import mu, sigma
from . import _nutrient
from ._common import _INF

Material = Callable[[float], float]


def neo_hookean_material(modulus_ratio: float = 1.0) -> Material:
    """α(n) of the Fig 1.5 neo-Hookean tissue σ = µ/3 (α² − 1/α), µ = modulus_ratio abs(σ*) (Fig 1.5).

    Parameters
    ----------
    modulus_ratio : float
        µ/abs(σ*) > 0; Fig 1.5 takes µ_n = µ_t = µ_h = −σ*, i.e. 1.

    Returns
    -------
    callable
        n ↦ α with n = σ/abs(σ*), the real positive root of the cubic (1.2b) with modulus µ/3.
    """
    ratio = Parameter(sp.Symbol("modulus_ratio", positive=True), 0, _INF, meaning="mu/|sigma*| > 0")
    value = float(ratio.validate(modulus_ratio))
    root = _scalar_root()

    def stretch(stress: float) -> float:
        return root(stress, value / 3.0)

    return stretch


@cache
def _scalar_root() -> Callable[[float, float], float]:
    # the closed-form root (1.2b) for scalars: lambdified with ``math``, a Piecewise evaluates one
    # branch only, some 100 times faster than the array twin inside a root finder
    record = chapter["1.2b"]
    return lambdified([sigma, mu], record.result.rhs, "math")


_FIG_1_5 = {"d": 3.0, "Lh": 2.5, "t_end": 100.0}


def _default_materials() -> dict[str, Material]:
    return {"n": neo_hookean_material(), "t": neo_hookean_material(), "h": neo_hookean_material()}


def _check_materials(materials: Mapping[str, Material], top: float) -> None:
    if set(materials) != {"n", "t", "h"}:
        raise ValueError(
            "parameter 'materials' must map 'n', 't', 'h' to stretch functions alpha(n); "
            f"got {sorted(materials)}"
        )
    grid = np.linspace(-1.0, top, 121)
    for name, material in materials.items():
        if not callable(material):
            raise ValueError(f"material {name!r} must be callable n -> alpha; got {material!r}")
        values = np.array([float(material(float(g))) for g in grid])
        if not np.all(np.isfinite(values)) or np.any(values <= 0):
            raise ValueError(f"material {name!r} must give a finite stretch alpha > 0 for n in [-1, {top:g}]")
        steps = np.diff(values)
        if np.any(steps <= 0):
            where = int(np.argmax(steps <= 0))
            raise ValueError(
                f"material {name!r} is not monotone: alpha(n) does not increase between "
                f"n = {grid[where]:.4g} and n = {grid[where + 1]:.4g} (the chapter needs a monotone law)"
            )


def _stress_root(constraint: Callable[[float], float], start: float = 0.0) -> float:
    """The n at which the increasing ``constraint(n)`` vanishes: bracketed brentq."""
    low, high = min(start, -1.0) - 1e-9, max(start, 0.0) + 1e-9
    for _ in range(200):
        if constraint(low) <= 0:
            break
        low = -1.0 + 2.0 * (low + 1.0) if low < -1.0 else low - 1.0
    for _ in range(200):
        if constraint(high) >= 0:
            break
        high = 2.0 * high + 1.0
    if not constraint(low) <= 0 <= constraint(high):
        raise ValueError("no stress satisfies the wall constraint for these lengths and materials")
    return _nutrient._root(constraint, low, high)


class LayeredTumour:
    """The solution of the closed systems (1.26)–(1.27) and (1.29)–(1.31), in the variables (1.23).

    Attributes
    ----------
    d, Lh, L0, t_end
        The wall, the healthy layer's reference length, the tumour's initial grown length, the span.
    t_switch
        When the front reaches l = 1 (Phase 1 → 2); ``math.inf`` if not within ``t_end``.
    l_inf
        The asymptote (1.32) of the front, d − α_h(−1) L_h.
    n0
        The initial stress.
    """

    def __init__(
        self, d: float, Lh: float, L0: float, t_end: float, materials: Mapping[str, Material]
    ) -> None:
        self.d, self.Lh, self.L0, self.t_end = d, Lh, L0, t_end
        self.materials = dict(materials)
        _check_materials(self.materials, 1.0)
        alpha_n_, alpha_t_, alpha_h_ = (self.materials[key] for key in ("n", "t", "h"))
        self._alpha = (alpha_n_, alpha_t_, alpha_h_)
        self.n0 = _stress_root(lambda m: L0 * alpha_t_(m) + Lh * alpha_h_(m) - d)
        if self.n0 <= -1.0:
            raise ValueError(
                f"the layers start at or beyond the homeostatic stress (n0 = {self.n0:.6g} <= -1), so "
                "nothing grows: parameter 'd' must exceed L0 alpha_t(-1) + Lh alpha_h(-1) = "
                f"{L0 * alpha_t_(-1.0) + Lh * alpha_h_(-1.0):.6g}"
            )
        if self.n0 > 0.0:
            _check_materials(self.materials, self.n0 + 1.0)
        if alpha_t_(self.n0) * L0 >= 1.0:
            raise ValueError(
                f"the tumour starts at or beyond the permeation length (l(0) = {alpha_t_(self.n0) * L0:.6g} "
                ">= 1, Phase 2): parameter 'L0' must give alpha_t(n0) L0 < 1"
            )
        self.l_inf = float(chapter["1.32"].twin(d=d, L_h=Lh, alpha_h_star=alpha_h_(-1.0)))
        self._solve()

    # -- the two phases --------------------------------------------------------------------------
    def _stress1(self, length: float) -> float:
        _, alpha_t_, alpha_h_ = self._alpha
        return _stress_root(lambda m: length * alpha_t_(m) + self.Lh * alpha_h_(m) - self.d, self.n0)

    def _stress2(self, total: float) -> float:
        alpha_n_, alpha_t_, alpha_h_ = self._alpha
        return _stress_root(
            lambda m: alpha_n_(m) * (total - 1.0 / alpha_t_(m)) + 1.0 + alpha_h_(m) * self.Lh - self.d,
            self.n0,
        )

    def _solve(self) -> None:
        growth1, growth2 = chapter["1.27"].twin, chapter["1.29"].twin
        alpha_t_ = self._alpha[1]

        def phase1(_: float, y: np.ndarray) -> list[float]:
            stress = self._stress1(float(y[0]))
            # (1.27) continued past l = 1 (its constraint ignored): the stages of the step in which
            # the event l = 1 falls may overshoot it, and must see the smooth Phase 1 law, no kink
            return [growth1.branch(0, n=stress, alpha_t=alpha_t_(stress), L=float(y[0]))]

        def reaches(_: float, y: np.ndarray) -> float:
            return alpha_t_(self._stress1(float(y[0]))) * float(y[0]) - 1.0

        reaches.terminal = True  # type: ignore[attr-defined]

        def phase2(_: float, y: np.ndarray) -> list[float]:
            return [growth2(n=self._stress2(float(y[0])))]

        # an absolute tolerance below L0 itself: a tumour that starts tiny stays positive
        first = _solve_ivp(
            phase1,
            (0.0, self.t_end),
            [self.L0],
            events=reaches,
            dense_output=True,
            rtol=1e-11,
            atol=min(1e-14, 1e-13 * self.L0),
        )
        self._first = first.sol
        if first.t_events[0].size:
            self.t_switch = float(first.t_events[0][0])
            start = float(first.y_events[0][0][0])
            second = _solve_ivp(
                phase2,
                (self.t_switch, max(self.t_end, self.t_switch)),
                [start],
                dense_output=True,
                rtol=1e-11,
            )
            self._second = second.sol
        else:
            self.t_switch = math.inf
            self._second = None

    def _times(self, t: ArrayLike) -> np.ndarray:
        return Parameter(
            sp.Symbol("t"),
            0,
            self.t_end,
            lower_open=False,
            upper_open=False,
            meaning=f"time in [0, t_end = {self.t_end:g}]",
        ).validate(t)

    def _state(self, time: float) -> tuple[int, float]:
        if time <= self.t_switch:
            return 1, float(self._first(time)[0])
        return 2, float(self._second(time)[0])

    def n(self, t: ArrayLike) -> Any:
        """The dimensionless stress n(t) = σ/abs(σ*) over both phases (Fig 1.5, left)."""
        times = self._times(t)
        out = np.array(
            [self._stress1(v) if p == 1 else self._stress2(v) for p, v in map(self._state, times.ravel())]
        )
        return float(out[0]) if times.ndim == 0 else out.reshape(times.shape)

    def l(self, t: ArrayLike) -> Any:  # noqa: E743 (the chapter's name)
        """The front l(t) in units of a over both phases (Fig 1.5, right)."""
        times = self._times(t)
        alpha_n_, alpha_t_, _ = self._alpha
        values = []
        for phase, value in map(self._state, times.ravel()):
            if phase == 1:
                values.append(alpha_t_(self._stress1(value)) * value)
            else:
                stress = self._stress2(value)
                values.append(alpha_n_(stress) * (value - 1.0 / alpha_t_(stress)) + 1.0)
        out = np.array(values)
        return float(out[0]) if times.ndim == 0 else out.reshape(times.shape)

    def __repr__(self) -> str:
        return (
            f"LayeredTumour(d={self.d!r}, Lh={self.Lh!r}, L0={self.L0!r}, t_end={self.t_end!r}, "
            f"t_switch={self.t_switch:.6g}, l_inf={self.l_inf:.6g})"
        )


def layered(
    d: float = _FIG_1_5["d"],
    Lh: float = _FIG_1_5["Lh"],
    L0: float | None = None,
    t_end: float = _FIG_1_5["t_end"],
    materials: Mapping[str, Material] | None = None,
) -> LayeredTumour:
    """The stress-coupled layered tumour of Fig 1.5, (1.26)–(1.31), in the variables (1.23) (1.32).

    Parameters
    ----------
    d : float
        Distance from the tumour's centre to the wall, in units of the permeation length a.
        Default 3 (the chapter gives no value).
    Lh : float
        Reference length of the healthy layer, default 2.5.
    L0 : float, optional
        Initial grown length of the tumour; default ``d - Lh``, a stress-free start (Fig 1.5).
    t_end : float
        End of the solution, in units of 1/(κ u0); default 100.
    materials : mapping, optional
        ``{"n": α_n, "t": α_t, "h": α_h}``, each a monotone increasing stretch α(n) of the
        dimensionless stress n = σ/abs(σ*). Default: the Fig 1.5 neo-Hookean tissues
        σ = µ/3 (α² − 1/α) with µ = −σ* (:func:`neo_hookean_material`).

    Returns
    -------
    LayeredTumour
        With ``t_switch``, ``l_inf`` and the callables ``n(t)``, ``l(t)`` over both phases.

    Raises
    ------
    ValueError
        For non-positive or non-finite lengths, d not larger than the initial lengths, a start at
        or beyond the homeostatic stress, a start in Phase 2, or a material that is not monotone.
    """
    names = {"d": d, "Lh": Lh, "t_end": t_end}
    if L0 is not None:
        names["L0"] = L0
    for name, value in names.items():
        Parameter(
            sp.Symbol(name),
            0,
            _INF,
            lower_open=name != "t_end",
            meaning=f"{name} >= 0" if name == "t_end" else f"{name} > 0",
        ).validate(value)
    start = float(d) - float(Lh) if L0 is None else float(L0)
    if start <= 0:
        raise ValueError(
            f"parameter 'd' ({d!r}) must be larger than 'Lh' ({Lh!r}) for a stress-free start (L0 = d - Lh)"
        )
    if float(d) <= max(start, float(Lh)):
        raise ValueError(
            f"parameter 'd' ({d!r}) must be larger than the initial lengths L0 = {start!r} and Lh = {Lh!r}"
        )
    chosen = _default_materials() if materials is None else materials
    if not isinstance(chosen, Mapping):
        raise ValueError(
            f"parameter 'materials' must be a mapping {{'n', 't', 'h'}} -> alpha(n); got {chosen!r}"
        )
    return LayeredTumour(float(d), float(Lh), start, float(t_end), chosen)


# ------------------------------------------------------------ the dimensional model, for (1.32)
