"""The independent computation behind the balance laws' checks (§1.3.2): a 1D body with random smooth
fields on a material interval moved by the flow, its integrals by Gauss–Legendre quadrature and its
rates by differences in time (never the local forms (1.40)–(1.46) it checks)."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import sympy as sp

from .._numeric import lambdified
from .._numeric import solve_ivp_strict as _solve_ivp
from ..symbols import t_real as _tt
from ..symbols import x_real as _x

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(40)


def _field(rng: np.random.Generator, offset: float = 0.0, amplitude: float = 1.0) -> sp.Expr:
    """A smooth random field c0 + c1 x + c2 t + c3 sin(k x + w t + φ) (positive for offset > 1)."""
    c0, c1, c2, c3 = (amplitude * v for v in rng.uniform(-1.0, 1.0, 4))
    k_, w_, phase = rng.uniform(0.5, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(0.0, 2 * math.pi)
    if offset:
        return sp.Float(offset) + 0.3 * amplitude * (sp.sin(k_ * _x + w_ * _tt + phase) + c1 * _x / 4)
    return c0 + c1 * _x + c2 * _tt + c3 * sp.sin(k_ * _x + w_ * _tt + phase)


class _Body1D:
    """Random smooth fields on a material interval of a 1D body, with the interval moved by the flow.

    ``fields`` holds SymPy expressions in x, t; :meth:`space_time`, :meth:`boundary` and
    :meth:`space` integrate a field (given as an expression) by Gauss–Legendre quadrature over
    the moving interval.
    """

    def __init__(self, p: Mapping[str, float]) -> None:
        rng = np.random.default_rng(int(1e6 * p["seed"]))
        self.end = p["t_end"]
        f = {
            "rho": _field(rng, offset=2.0),
            "v": _field(rng, amplitude=0.6),
            "T": _field(rng),
            "p_bar": _field(rng),
            "b": _field(rng),
            "eps": _field(rng),
            "q": _field(rng),
            "r": _field(rng),
            "eps_bar": _field(rng),
            "eta": _field(rng),
            "theta": _field(rng, offset=2.0),
            "eta_bar": _field(rng),
        }
        rho, v = f["rho"], f["v"]
        # the local mass balance (1.37 localised) defines the growth rate of the fields
        f["gamma"] = (sp.diff(rho, _tt) + sp.diff(rho * v, _x)) / rho
        self.fields = f
        velocity_fn = lambdified((_x, _tt), v, "numpy")
        ends = _solve_ivp(
            lambda time, y: [velocity_fn(y[0], time), velocity_fn(y[1], time)],
            (0.0, self.end),
            [0.0, p["length"]],
            dense_output=True,
            rtol=1e-13,
            atol=1e-15,
        )
        self.times = 0.5 * self.end * (_NODES + 1.0)
        self.time_weights = 0.5 * self.end * _WEIGHTS
        self.x1, self.x2 = ends.sol(self.times)
        self._start, self._stop = (0.0, p["length"]), tuple(ends.sol(self.end))

    def material(self, expr: sp.Expr) -> sp.Expr:
        """The material derivative f˙ = ∂f/∂t + v ∂f/∂x."""
        return sp.diff(expr, _tt) + self.fields["v"] * sp.diff(expr, _x)

    @staticmethod
    def _numeric(expr: sp.Expr) -> Callable[..., Any]:
        fn = lambdified((_x, _tt), expr, "numpy")
        return lambda x, time: np.broadcast_to(fn(x, time), np.broadcast_shapes(np.shape(x), np.shape(time)))

    def space_time(self, values: Callable[[np.ndarray, np.ndarray], Any]) -> float:
        """∫₀^t_end ∫_{x1(t)}^{x2(t)} values(x, t) dx dt."""
        half = 0.5 * (self.x2 - self.x1)
        xs = self.x1[:, None] + half[:, None] * (_NODES[None, :] + 1.0)
        inner = np.asarray(values(xs, self.times[:, None]), dtype=float) @ _WEIGHTS * half
        return float(inner @ self.time_weights)

    def integrate(self, expr: sp.Expr) -> float:
        return self.space_time(self._numeric(expr))

    def boundary(self, expr: sp.Expr) -> float:
        """∫₀^t_end [f(x2(t), t) − f(x1(t), t)] dt: the flux through the ends (outward normals ±1)."""
        fn = self._numeric(expr)
        return float((fn(self.x2, self.times) - fn(self.x1, self.times)) @ self.time_weights)

    def change(self, expr: sp.Expr) -> float:
        """∫ f dx over the interval at t_end minus the same at t = 0."""
        fn = self._numeric(expr)
        out = 0.0
        for (low, high), time, sign in ((self._stop, self.end, 1.0), (self._start, 0.0, -1.0)):
            half = 0.5 * (high - low)
            out += sign * float(fn(low + half * (_NODES + 1.0), time) @ _WEIGHTS) * half
        return out

    def at_times(self, expr: sp.Expr) -> np.ndarray:
        """∫_{x1(t)}^{x2(t)} f dx at each quadrature time."""
        fn = self._numeric(expr)
        half = 0.5 * (self.x2 - self.x1)
        xs = self.x1[:, None] + half[:, None] * (_NODES[None, :] + 1.0)
        return np.asarray(fn(xs, self.times[:, None]), dtype=float) @ _WEIGHTS * half

    def jump(self, expr: sp.Expr) -> np.ndarray:
        fn = self._numeric(expr)
        return fn(self.x2, self.times) - fn(self.x1, self.times)


_BODY_SPACE = {"seed": (0.0, 1.0), "t_end": (0.2, 1.0), "length": (0.5, 2.0)}


def _args(body: _Body1D, **exprs: sp.Expr) -> Callable[[np.ndarray, np.ndarray], dict[str, np.ndarray]]:
    fns = {name: body._numeric(e) for name, e in exprs.items()}
    return lambda xs, ts: {name: fn(xs, ts) for name, fn in fns.items()}
