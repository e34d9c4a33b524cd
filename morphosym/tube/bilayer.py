"""The grown bilayer tube: residual stress, the free tube's axial stretch, and the opening angle
(built on the layer records T.1–T.7; :func:`bilayer` is the public entry point).

Two perfectly bonded layers, A <= R <= H (inner) and H <= R <= B (outer), each with its own constant
growth (γ_r, γ_θ, γ_z) and neo-Hookean modulus. The current inner radius a solves σ_rr(b) = 0 with
σ_rr(a) = −P, chaining the layer's radial stress (T.2) through the interface; the free tube's axial
stretch solves N = 0 with the layers' axial forces (T.5); the ring cut along a radius opens to
θ = κΘ with σ_rr(b) = 0 and ∫σ_rr r dr = 0 (T.6, T.7), and its opening angle is Φ = 2π(1 − κ).
Every formula is a record's numeric twin; nothing here is derived twice.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import mpmath
import numpy as np
from scipy.optimize import brentq

from .._derivation import chapter
from .._numeric import ArrayLike, lambdified, real_number
from .._numeric import number_triple as _triple
from .._numeric import positive_number as _positive
from ._common import (
    R0,
    StateEnds,
    axial_stress,
    gamma_r,
    gamma_theta,
    gamma_z,
    in_wall,
    lam,
    mu,
    opening,
    r,
    r0,
    sigma0,
)

__all__ = ["Bilayer", "bilayer"]

AXIAL = ("plane-strain", "free")


_ARGUMENTS = (r, R0, r0, gamma_r, gamma_theta, gamma_z, lam, opening, mu, sigma0)
_AXIAL_STRESS: Callable[..., Any] = lambdified(_ARGUMENTS, axial_stress(), "numpy")


class _Formula:
    """A record's result (the same SymPy expression its twin evaluates), compiled once for the solvers,
    which call it many times inside root finders; the twins validate their inputs, these do not."""

    def __init__(self, label: str) -> None:
        self.label = label
        self._function: Callable[..., Any] | None = None

    def __call__(self, **values: Any) -> Any:
        if self._function is None:
            self._function = lambdified(_ARGUMENTS, chapter[self.label].result.rhs, "numpy")
        return self._function(*(values[name] for name in _ORDER))

    def mp(self, **values: Any) -> Any:
        """The same formula in mpmath, at the working precision of the caller."""
        if self._mp is None:
            self._mp = lambdified(_ARGUMENTS, chapter[self.label].result.rhs, "mpmath")
        return self._mp(*(values[name] for name in _ORDER))

    _mp: Callable[..., Any] | None = None


_FORMULA = {label: _Formula(label) for label in ("T.2", "T.3", "T.5", "T.7")}


@dataclass(frozen=True)
class Bilayer:
    """A grown bilayer tube in equilibrium (T.1–T.7): its current radii, axial stretch and stresses.

    Attributes
    ----------
    a, h, b : float
        Current radii of the inner face, the interface and the outer face.
    axial_stretch : float
        λ (1 in plane strain; the free tube's, with no resultant axial force, otherwise).
    kappa : float
        The opening factor θ = κΘ (1 for the intact tube; the opened sector's otherwise).
    """

    A: float
    H: float
    B: float
    inner: tuple[float, float, float]
    outer: tuple[float, float, float]
    mu_inner: float
    mu_outer: float
    axial: str
    pressure: float
    a: float
    h: float
    b: float
    axial_stretch: float
    kappa: float = 1.0
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def _layer(self, which: str, radius: Any) -> dict[str, Any]:
        inner = which == "inner"
        gr, gt, gz = self.inner if inner else self.outer
        values = {
            "R0": self.A if inner else self.H,
            "r0": self.a if inner else self.h,
            "gamma_r": gr,
            "gamma_theta": gt,
            "gamma_z": gz,
            "lambda": self.axial_stretch,
            "kappa": self.kappa,
            "mu": self.mu_inner if inner else self.mu_outer,
            "sigma_0": -self.pressure if inner else _interface_stress(self),
        }
        return {"r": radius, **values}

    def stress(self, radius: ArrayLike) -> tuple[Any, Any, Any]:
        """(σ_rr, σ_θθ, σ_zz) at current radius r in [a, b] (T.2, T.3); at r = h the inner layer's value.

        Parameters
        ----------
        radius : float or array
            Current radius, a <= r <= b.

        Returns
        -------
        tuple
            Floats for a float, arrays for an array.
        """
        where = in_wall(radius, self.a, self.b)
        if "exact" in self._cache:
            return _exact_stress(self, radius, where)
        out = [np.empty_like(where) for _ in range(3)]
        for which, mask in (("inner", where <= self.h), ("outer", where > self.h)):
            if not np.any(mask):
                continue
            values = self._layer(which, where[mask])
            out[0][mask] = _FORMULA["T.2"](**values)
            out[1][mask] = _FORMULA["T.3"](**values)
            out[2][mask] = _AXIAL_STRESS(*(values[name] for name in _ORDER))
        if np.ndim(radius) == 0:
            return float(out[0]), float(out[1]), float(out[2])
        return out[0], out[1], out[2]

    def _stress_in(self, which: str, radius: float) -> float:
        """σ_rr at ``radius`` in the named layer (its own formula, at the interface too)."""
        return float(_FORMULA["T.2"](**self._layer(which, radius)))

    @property
    def hoop_jump(self) -> float:
        """The jump of σ_θθ across the interface, outer minus inner side (σ_rr is continuous there)."""
        inner = _FORMULA["T.3"](**self._layer("inner", self.h))
        outer = _FORMULA["T.3"](**self._layer("outer", self.h))
        return float(outer - inner)

    def axial_force(self) -> float:
        """The resultant axial force 2π ∫ σ_zz r dr over the wall (T.5): zero for the free tube."""
        return float(
            _FORMULA["T.5"](**self._layer("inner", self.h)) + _FORMULA["T.5"](**self._layer("outer", self.b))
        )

    def opened(self) -> Bilayer:
        """The ring cut along a radius, opened into a sector θ = κΘ in plane strain (T.6, T.7).

        Returns
        -------
        Bilayer
            The sector in equilibrium (σ_rr = 0 on both faces, no moment on the cut), with its κ and
            its residual stress (``stress``).
        """
        if "opened" not in self._cache:
            self._cache["opened"] = _open_exact(self) if "exact" in self._cache else _open(self)
        return self._cache["opened"]

    def opening_angle(self) -> float:
        """The opening angle Φ = 2π(1 − κ) of the cut ring, in radians, plane strain (T.6, T.7).

        Returns
        -------
        float
            Positive when the ring opens, negative when its ends overlap.
        """
        opened = self.opened()
        if "exact" in opened._cache:  # 1 − κ from the exact κ: a small opening keeps its digits
            dps, state = opened._cache["exact"]
            with mpmath.workdps(dps):
                return float(2 * mpmath.pi * (1 - state["kappa"]))
        return 2 * math.pi * (1 - opened.kappa)


_ORDER = ("r", "R0", "r0", "gamma_r", "gamma_theta", "gamma_z", "lambda", "kappa", "mu", "sigma_0")


def _interface_stress(t: Bilayer) -> float:
    return float(
        _FORMULA["T.2"](
            r=t.h,
            R0=t.A,
            r0=t.a,
            gamma_r=t.inner[0],
            gamma_theta=t.inner[1],
            gamma_z=t.inner[2],
            **{"lambda": t.axial_stretch},
            kappa=t.kappa,
            mu=t.mu_inner,
            sigma_0=-t.pressure,
        )
    )


def _radii(
    a: float,
    A: float,
    H: float,
    B: float,
    inner: Sequence[float],
    outer: Sequence[float],
    lam_: float,
    kappa: float,
) -> tuple[float, float]:
    j_inner, j_outer = math.prod(inner), math.prod(outer)
    h = math.sqrt(a * a + j_inner * (H * H - A * A) / (kappa * lam_))
    b = math.sqrt(h * h + j_outer * (B * B - H * H) / (kappa * lam_))
    return h, b


def _state(a: float, spec: dict[str, Any], lam_: float, kappa: float) -> Bilayer:
    h, b = _radii(a, spec["A"], spec["H"], spec["B"], spec["inner"], spec["outer"], lam_, kappa)
    return Bilayer(**spec, a=a, h=h, b=b, axial_stretch=lam_, kappa=kappa)


def _outer_stress(a: float, spec: dict[str, Any], lam_: float, kappa: float) -> float:
    t = _state(a, spec, lam_, kappa)
    values = t._layer("outer", t.b)
    return float(_FORMULA["T.2"](**values))


def _solve_inner_radius(spec: dict[str, Any], lam_: float, kappa: float) -> float:
    """a from σ_rr(b) = 0 (σ_rr(a) = −P): the chained layer stress (T.2), by a bracketed root."""
    low, high = 1e-8 * spec["A"], 2.0 * spec["B"]
    f_low = _outer_stress(low, spec, lam_, kappa)
    for _ in range(60):
        if _outer_stress(high, spec, lam_, kappa) > 0:
            break
        high *= 2.0
    else:
        raise StateEnds("no equilibrium: the outer face stays in compression for every inner radius")
    if not f_low < 0:
        raise StateEnds(
            "no equilibrium with an open bore: the growth closes the inner face (a → 0); reduce the inner "
            "layer's growth or the pressure"
        )
    return float(
        brentq(
            _outer_stress,
            low,
            high,
            args=(spec, lam_, kappa),
            xtol=1e-15 * spec["B"],
            rtol=1e-15,
            maxiter=500,
        )
    )


def _free_stretch(spec: dict[str, Any]) -> float:
    def force(lam_: float) -> float:
        a = _solve_inner_radius(spec, lam_, 1.0)
        return _state(a, spec, lam_, 1.0).axial_force()

    low, high = 0.9, 1.1
    for _ in range(60):
        if force(low) * force(high) < 0:
            break
        low, high = low / 1.3, high * 1.3
    else:
        raise StateEnds("no axial stretch makes the resultant axial force vanish")
    return float(brentq(force, low, high, xtol=1e-15, rtol=1e-15, maxiter=500))


def _open(t: Bilayer) -> Bilayer:
    spec = {
        "A": t.A,
        "H": t.H,
        "B": t.B,
        "inner": t.inner,
        "outer": t.outer,
        "mu_inner": t.mu_inner,
        "mu_outer": t.mu_outer,
        "axial": "plane-strain",
        "pressure": 0.0,
    }

    def parts(kappa: float) -> tuple[float, float]:
        a = _solve_inner_radius(spec, 1.0, kappa)
        s = _state(a, spec, 1.0, kappa)
        return (
            float(_FORMULA["T.7"](**s._layer("inner", s.h))),
            float(_FORMULA["T.7"](**s._layer("outer", s.b))),
        )

    def moment(kappa: float) -> float:
        return sum(parts(kappa))

    def resolved(kappa: float) -> bool:
        """Whether float64 tells the moment's sign at κ: the layers' moments cancel to it, and it must
        stand clear of their rounding (an apparent root in that noise is none)."""
        inner, outer = parts(kappa)
        return abs(inner + outer) > 1e-10 * (abs(inner) + abs(outer))

    low, high = 0.95, 1.05
    while True:
        if moment(low) * moment(high) < 0 and resolved(low) and resolved(high):
            break
        if (low, high) == _KAPPA:
            turns = 2 * (1 - _KAPPA[0])
            raise ValueError(
                f"no opened configuration: the cut ring's moment does not vanish for any κ in "
                f"[{_KAPPA[0]}, {_KAPPA[1]}] (opening angles Φ = 2π(1 − κ) up to {turns:.2f}π) where float64 "
                "resolves it: the growth mismatch opens the ring nearly or wholly to a line, or further"
            )
        low = max(min(low - 0.1, low / 1.5), _KAPPA[0])
        high = min(max(high + 0.1, high * 1.5), _KAPPA[1])
    kappa = float(brentq(moment, low, high, xtol=1e-15, rtol=1e-15, maxiter=500))
    return _state(_solve_inner_radius(spec, 1.0, kappa), spec, 1.0, kappa)


#: the opening factors κ (θ = κΘ) searched for the cut ring's equilibrium
_KAPPA = (0.02, 50.0)

#: the radii the solver takes (squares and logarithms of radii stay far from float64's limits)
_SCALE = (1e-100, 1e100)


def bilayer(
    A: float,
    H: float,
    B: float,
    inner: Sequence[float],
    outer: Sequence[float],
    mu_inner: float = 1.0,
    mu_outer: float = 1.0,
    axial: str = "plane-strain",
    pressure: float = 0.0,
    W: Any = None,
) -> Bilayer | Any:
    """The grown bilayer tube in equilibrium, faces traction-free (or an inner pressure) (T.1–T.7).

    Parameters
    ----------
    A, H, B : float
        Reference radii of the inner face, the interface and the outer face, 0 < A < H < B.
    inner, outer : sequence of three floats
        Each layer's growth (γ_r, γ_θ, γ_z), all > 0.
    mu_inner, mu_outer : float
        Neo-Hookean shear moduli, > 0.
    axial : str
        ``"plane-strain"`` (λ = 1) or ``"free"`` (λ with no resultant axial force).
    pressure : float
        Pressure on the inner face, σ_rr(a) = −P (default 0).
    W : sympy expression in I1, I2, or a pair of them, optional
        The strain energy per unit modulus, numeric constants (:mod:`morphosym.constitutive`,
        :func:`~morphosym.constitutive.parse_energy`): layer i stores µ_i·W (µ_i·W_i for a pair
        (W_inner, W_outer)). Default neo-Hookean, solved by the closed forms T.1–T.7; any other W by
        quadrature of the radial equilibrium (:class:`~morphosym.tube._general.GeneralBilayer`, the
        same ``a``, ``h``, ``b``, ``axial_stretch``, ``stress``, ``axial_force``, ``hoop_jump``,
        ``opened`` and ``opening_angle``).

    Returns
    -------
    Bilayer
        With ``a``, ``h``, ``b``, ``axial_stretch``, ``stress(r)`` and ``opening_angle()``.
    """
    A_, H_, B_ = (_positive(name, value) for name, value in (("A", A), ("H", H), ("B", B)))
    if not A_ < H_:
        raise ValueError(f"A must be < H (the inner layer A <= R <= H), got A={A!r}, H={H!r}")
    if not H_ < B_:
        raise ValueError(f"H must be < B (the outer layer H <= R <= B), got H={H!r}, B={B!r}")
    if axial not in AXIAL:
        raise ValueError(f"axial must be one of {', '.join(AXIAL)}, got {axial!r}")
    pressure_ = real_number("pressure", pressure)
    for name, value in (("A", A_), ("B", B_)):
        if not _SCALE[0] <= value <= _SCALE[1]:
            raise ValueError(
                f"{name} must be a radius from {_SCALE[0]:g} to {_SCALE[1]:g} (the problem is free of "
                f"scale: measure the radii in a unit that brings them there), got {value!r}"
            )
    spec = {
        "A": A_,
        "H": H_,
        "B": B_,
        "inner": _triple("inner", inner),
        "outer": _triple("outer", outer),
        "mu_inner": _positive("mu_inner", mu_inner),
        "mu_outer": _positive("mu_outer", mu_outer),
        "axial": axial,
        "pressure": pressure_,
    }
    if W is not None:
        from ._general import general_bilayer

        return general_bilayer(spec, W)
    lam_ = 1.0 if axial == "plane-strain" else _free_stretch(spec)
    tube = _state(_solve_inner_radius(spec, lam_, 1.0), spec, lam_, 1.0)
    return _refined(tube, spec) if _small_stress(tube) else tube


# ------------------------------------------------------------------ a small residual stress, exactly
#: below this stress (over the smaller modulus), the stress is a small difference of the layers' O(1)
#: terms and float64 loses digits to the cancellation (relative error about 1e-16 over the stress):
#: the state is then solved again, and the stress evaluated, in mpmath at a precision that keeps
#: 15 digits of it
_SMALL = 1e-3


def _stress_scale(t: Bilayer) -> float:
    """The largest stress component over the wall (faces and interface), over the smaller modulus."""
    points = (("inner", t.a), ("inner", t.h), ("outer", t.h), ("outer", t.b))
    values = [abs(v) for which, radius in points for v in _float_stress(t, which, radius)]
    return max(values) / min(t.mu_inner, t.mu_outer)


def _float_stress(t: Bilayer, which: str, radius: float) -> list[float]:
    """(σ_rr, σ_θθ, σ_zz) at a radius of the named layer, by its own formulas, in float64."""
    values = t._layer(which, radius)
    stresses = (_FORMULA["T.2"](**values), _FORMULA["T.3"](**values))
    return [*(float(v) for v in stresses), float(_AXIAL_STRESS(*(values[name] for name in _ORDER)))]


def _small_stress(t: Bilayer) -> bool:
    return _stress_scale(t) < _SMALL


def _digits(t: Bilayer) -> int:
    """The working precision that keeps 15 digits of a stress of this size (at most 80)."""
    scale = max(_stress_scale(t), 1e-60)
    return min(80, 25 + math.ceil(-math.log10(scale)))


def _mp_layer(spec: dict[str, Any], which: str, radius: Any, state: dict[str, Any]) -> dict[str, Any]:
    inner = which == "inner"
    gr, gt, gz = spec["inner"] if inner else spec["outer"]
    return {
        "r": radius,
        "R0": mpmath.mpf(spec["A"] if inner else spec["H"]),
        "r0": state["a"] if inner else state["h"],
        "gamma_r": mpmath.mpf(gr),
        "gamma_theta": mpmath.mpf(gt),
        "gamma_z": mpmath.mpf(gz),
        "lambda": state["lam"],
        "kappa": state["kappa"],
        "mu": mpmath.mpf(spec["mu_inner"] if inner else spec["mu_outer"]),
        "sigma_0": -mpmath.mpf(spec["pressure"]) if inner else state["interface"],
    }


def _mp_state(spec: dict[str, Any], a: Any, lam_: Any, kappa: Any) -> dict[str, Any]:
    j_inner, j_outer = (mpmath.fprod(mpmath.mpf(g) for g in spec[w]) for w in ("inner", "outer"))
    A, H, B = (mpmath.mpf(spec[k]) for k in ("A", "H", "B"))
    h = mpmath.sqrt(a * a + j_inner * (H * H - A * A) / (kappa * lam_))
    b = mpmath.sqrt(h * h + j_outer * (B * B - H * H) / (kappa * lam_))
    state = {"a": a, "h": h, "b": b, "lam": lam_, "kappa": kappa, "interface": mpmath.mpf(0)}
    state["interface"] = _FORMULA["T.2"].mp(**_mp_layer(spec, "inner", h, state))
    return state


def _mp_inner_radius(spec: dict[str, Any], lam_: Any, kappa: Any, start: float) -> Any:
    """a from σ_rr(b) = 0, by secant iterations from the float64 root (the same chained T.2)."""

    def outer(a: Any) -> Any:
        state = _mp_state(spec, a, lam_, kappa)
        return _FORMULA["T.2"].mp(**_mp_layer(spec, "outer", state["b"], state))

    a0 = mpmath.mpf(start)
    return mpmath.findroot(outer, (a0 * (1 - mpmath.mpf(10) ** -8), a0), solver="secant")


def _spec(t: Bilayer, axial: str | None = None, pressure: float | None = None) -> dict[str, Any]:
    return {
        "A": t.A,
        "H": t.H,
        "B": t.B,
        "inner": t.inner,
        "outer": t.outer,
        "mu_inner": t.mu_inner,
        "mu_outer": t.mu_outer,
        "axial": t.axial if axial is None else axial,
        "pressure": t.pressure if pressure is None else pressure,
    }


def _refined(t: Bilayer, spec: dict[str, Any]) -> Bilayer:
    """The tube's state solved again in mpmath (a small stress: see :data:`_SMALL`)."""
    dps = _digits(t)
    with mpmath.workdps(dps):
        one = mpmath.mpf(1)
        if spec["axial"] == "free":

            def force(lam_: Any) -> Any:
                a = _mp_inner_radius(spec, lam_, one, t.a)
                state = _mp_state(spec, a, lam_, one)
                inner = _FORMULA["T.5"].mp(**_mp_layer(spec, "inner", state["h"], state))
                return inner + _FORMULA["T.5"].mp(**_mp_layer(spec, "outer", state["b"], state))

            lam0 = mpmath.mpf(t.axial_stretch)
            lam_ = mpmath.findroot(force, (lam0 * (1 - mpmath.mpf(10) ** -8), lam0), solver="secant")
        else:
            lam_ = one
        a = _mp_inner_radius(spec, lam_, one, t.a)
        state = _mp_state(spec, a, lam_, one)
    return _exact_tube(spec, state, dps)


def _exact_tube(spec: dict[str, Any], state: dict[str, Any], dps: int) -> Bilayer:
    tube = Bilayer(
        **spec,
        a=float(state["a"]),
        h=float(state["h"]),
        b=float(state["b"]),
        axial_stretch=float(state["lam"]),
        kappa=float(state["kappa"]),
    )
    tube._cache["exact"] = (dps, state)
    return tube


def _exact_stress(t: Bilayer, radius: ArrayLike, where: np.ndarray) -> tuple[Any, Any, Any]:
    """(σ_rr, σ_θθ, σ_zz) from the mpmath state, rounded to float64 at the end."""
    dps, state = t._cache["exact"]
    spec = _spec(t)
    out = [np.empty_like(where) for _ in range(3)]
    with mpmath.workdps(dps):
        for index, value in np.ndenumerate(where):
            # the radius as a point of the exact wall (the faces and the interface exactly)
            r_ = {t.a: state["a"], t.h: state["h"], t.b: state["b"]}.get(
                float(value), mpmath.mpf(float(value))
            )
            which = "inner" if r_ <= state["h"] else "outer"
            values = _mp_layer(spec, which, r_, state)
            out[0][index] = float(_FORMULA["T.2"].mp(**values))
            out[1][index] = float(_FORMULA["T.3"].mp(**values))
            out[2][index] = float(_AXIAL_STRESS_MP(*(values[name] for name in _ORDER)))
    if np.ndim(radius) == 0:
        return float(out[0]), float(out[1]), float(out[2])
    return out[0], out[1], out[2]


_AXIAL_STRESS_MP: Callable[..., Any] = lambdified(_ARGUMENTS, axial_stress(), "mpmath")


def _open_exact(t: Bilayer) -> Bilayer:
    """The cut ring of a tube with a small residual stress, solved in mpmath: κ from the vanishing
    moment on the cut (T.7), by secant iterations from κ = 1 (a small stress opens the ring a little)."""
    dps, _ = t._cache["exact"]
    spec = _spec(t, "plane-strain", 0.0)
    with mpmath.workdps(dps):
        one = mpmath.mpf(1)

        def moment(kappa: Any) -> Any:
            a = _mp_inner_radius(spec, one, kappa, t.a)
            state = _mp_state(spec, a, one, kappa)
            inner = _FORMULA["T.7"].mp(**_mp_layer(spec, "inner", state["h"], state))
            return inner + _FORMULA["T.7"].mp(**_mp_layer(spec, "outer", state["b"], state))

        kappa = mpmath.findroot(moment, (one - mpmath.mpf(10) ** -3, one), solver="secant")
        a = _mp_inner_radius(spec, one, kappa, t.a)
        state = _mp_state(spec, a, one, kappa)
    return _exact_tube(spec, state, dps)
