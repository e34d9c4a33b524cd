"""The material point, numerically: stresses from W by complex steps, the growth ODE by scipy."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from ..._numeric import invert_increasing as _invert_law
from ..._numeric import lambdified
from ..._numeric import solve_ivp_strict as _solve_ivp
from ...symbols import (
    alpha,
)
from ._common import _INF

# ======================================================================= the numerics (primitive)
#: the flat indices of a 3x3 matrix: the nine entries perturbed by complex steps
_ENTRIES = np.arange(9)


def _complex_step_gradient(energy: Callable[[np.ndarray], Any], A: np.ndarray) -> np.ndarray:
    """∂W/∂A by complex steps (the nine perturbed matrices in one batch): exact to rounding for a W
    analytic in the entries of A."""
    step = 1e-30
    shifted = np.empty((9, 3, 3), dtype=complex)
    shifted[...] = A
    shifted.reshape(9, 9)[_ENTRIES, _ENTRIES] += 1j * step
    return (np.asarray(energy(shifted)).imag / step).reshape(3, 3)


def _neo_energy(modulus: float) -> Callable[[np.ndarray], Any]:
    """W(A) = µ/2 (tr A Aᵀ − 3), for one matrix or a stack of them."""
    return lambda A: modulus / 2 * (np.einsum("...ij,...ij->...", A, A) - 3)


def _mooney_energy(c1: float, c2: float) -> Callable[[np.ndarray], Any]:
    """W(A) = C1 (I1 − 3) + C2 (I2 − 3) of B = A Aᵀ, for one matrix or a stack of them."""

    def energy(A: np.ndarray) -> Any:
        B = A @ np.swapaxes(A, -1, -2)
        first = np.einsum("...ii->...", B)
        return c1 * (first - 3) + c2 * ((first**2 - np.einsum("...ij,...ji->...", B, B)) / 2 - 3)

    return energy


def _uniaxial_numeric(energy: Callable[[np.ndarray], Any], a: float) -> tuple[float, float]:
    """(T11, E11) at A = diag(a, a^−½, a^−½), free lateral faces: from (1.48) and the definition of E."""
    stretches = np.array([a, a**-0.5, a**-0.5])
    A = np.diag(stretches)
    P = _complex_step_gradient(energy, A)  # ∂W/∂A
    S = P @ A.T
    p = S[1, 1]  # T22 = (∂W/∂A Aᵀ)22 − p = 0
    T11 = S[0, 0] - p
    P_r = P - p * np.diag(1.0 / stretches)  # A^−T of the diagonal A
    E11 = float(energy(A).real) - (A.T @ P_r)[0, 0]  # E = W I − Aᵀ P_r, its (1, 1) entry
    return float(T11), float(E11)


@dataclass(frozen=True)
class _Point:
    """The material point's model: laws as callables of the elastic stretch."""

    stress: Callable[[float], float]
    eshelby: Callable[[float], float]
    passive: Callable[[float], float] | None = None
    fraction: float = 1.0  # area fraction of the active layer


def _elastic_stretch(model: _Point, control: str, value: float, g: float, hint: float | None = None) -> float:
    """α of the active layer: λ/g under displacement; under load from the load balance (brentq,
    its bracket started at ``hint``, the last α, where given)."""
    if control == "displacement":
        return value / g
    if model.passive is None:
        return _invert_law(model.stress, value, hint)
    total = _invert_law(
        lambda lam: model.fraction * model.stress(lam / g) + (1 - model.fraction) * model.passive(lam),
        value,
        None if hint is None else hint * g,
    )
    return total / g


def _simulate(
    model: _Point,
    law: str,
    control: str,
    value: float,
    rates: tuple[float, float],
    target: float,
    g0: float,
    times: np.ndarray,
    method: str = "DOP853",
) -> dict[str, Any]:
    """The material point's growth ODE by SciPy ODE integration: ġ = k (drive) g; Taber's ṫ* = b (T − t*) t*.

    ``method``: DOP853 (the checks, to 1e-11) or LSODA for the public :func:`material_point`, which
    may run for many relaxation times (the approach to homeostasis is stiff there).
    """
    fixed = None
    if control == "load" and model.passive is None:  # the load alone fixes α
        fixed = _elastic_stretch(model, control, value, 1.0)

    last: list[float] = []  # the last α: the next inversion's bracket starts there

    def rhs(_: float, y: np.ndarray) -> list[float]:
        a = fixed if fixed is not None else _elastic_stretch(model, control, value, y[0], *last[-1:])
        last[:] = [a]
        if law == "cauchy":
            return [rates[0] * (model.stress(a) - target) * y[0]]
        if law == "eshelby":
            return [rates[0] * (model.eshelby(a) - target) * y[0]]
        drive = model.stress(a) - y[1]
        return [rates[0] * drive * y[0], rates[1] * drive * y[1]]

    start = [g0] if law != "taber" else [g0, target]

    def escape(_: float, y: np.ndarray) -> float:  # g (or Taber's t*) leaves [x₀/1000, 1000 x₀]
        out = abs(math.log(max(y[0], 1e-300) / g0))
        if law == "taber":
            out = max(out, abs(math.log(max(y[1], 1e-300) / target)))
        return out - 3 * math.log(10)

    escape.terminal = True  # type: ignore[attr-defined]
    tolerances = {"rtol": 1e-11} if method == "DOP853" else {"rtol": 1e-10, "atol": 1e-12 * abs(g0)}
    solution = _solve_ivp(
        rhs,
        (0.0, float(times[-1])),
        start,
        t_eval=times,
        dense_output=True,
        events=escape,
        method=method,
        **tolerances,
    )
    states = np.asarray(solution.y, dtype=float).reshape(len(start), -1)  # empty if it escaped early
    reached = states.shape[1]
    g = np.full(times.shape, np.nan)
    g[:reached] = states[0]
    # α along the solution, each inversion started at the one before (as inside the right-hand side)
    a = np.full(times.shape, np.nan)
    for index, x in enumerate(g):
        if np.isfinite(x):
            before = a[index - 1] if index and np.isfinite(a[index - 1]) else None
            a[index] = _elastic_stretch(model, control, value, x, before)
    out = {
        "g": g,
        "alpha": a,
        "stress": np.array([model.stress(x) if np.isfinite(x) else np.nan for x in a]),
        "eshelby": np.array([model.eshelby(x) if np.isfinite(x) else np.nan for x in a]),
        "target": np.full(g.shape, target),
        "escaped": solution.t_events[0][0] if len(solution.t_events[0]) else None,
    }
    if law == "taber":
        out["target"][:reached] = states[1]
        out["target"][reached:] = np.nan
    out["sol"] = solution
    return out


def _fd_point(modulus: float) -> _Point:
    energy = _neo_energy(modulus)
    return _Point(lambda a: _uniaxial_numeric(energy, a)[0], lambda a: _uniaxial_numeric(energy, a)[1])


_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(30)


def _along(solution: Any, t1: float, t2: float, fn: Callable[[np.ndarray], np.ndarray]) -> float:
    """∫_{t1}^{t2} fn(state(t)) dt by Gauss–Legendre on the dense output."""
    ts = t1 + 0.5 * (t2 - t1) * (_NODES + 1)
    return float(fn(solution.sol(ts)) @ _WEIGHTS * 0.5 * (t2 - t1))


# ======================================================================= the public material point
LAWS = ("cauchy", "eshelby", "taber")
CONTROLS = ("displacement", "load")


@dataclass(frozen=True)
class MaterialPoint:
    """A simulated material point (1.50)–(1.51): the histories at the requested times.

    Attributes
    ----------
    times : ndarray
        The output times.
    growth : ndarray
        The growth stretch g(t) (G = diag(g, 1, 1)).
    elastic_stretch : ndarray
        The active material's axial elastic stretch α(t).
    stress : ndarray
        The axial Cauchy stress T11(t).
    eshelby : ndarray
        The axial Eshelby stress E11(t) = W − T11 (1.51b).
    target : ndarray
        The homeostatic value driving the law: t* (Cauchy), e* (Eshelby), or Taber's evolving t*(t).
    law, control : str
        As passed.
    escaped : float or None
        The time at which g left [g₀/1000, 1000 g₀] (unbounded growth or resorption, e.g. the
        unstable Eshelby law of (1.51d) blows up in finite time); the histories are NaN after it.
    """

    times: np.ndarray
    growth: np.ndarray
    elastic_stretch: np.ndarray
    stress: np.ndarray
    eshelby: np.ndarray
    target: np.ndarray
    law: str
    control: str
    escaped: float | None = None

    @property
    def distance(self) -> np.ndarray:
        """abs(driving stress − target): E11 − e* for the Eshelby law, T11 − t* otherwise."""
        drive = self.eshelby if self.law == "eshelby" else self.stress
        return np.abs(drive - self.target)


def _finite(name: str, value: Any, low: float = -_INF, high: float = _INF, open_low: bool = True) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"parameter {name!r} must be a real number; got {value!r}") from None
    inside = (number > low if open_low else number >= low) and number < high
    if not math.isfinite(number) or not inside:
        bound = "(" if open_low else "["
        raise ValueError(f"parameter {name!r} must lie in {bound}{low}, {high}); got {value!r}")
    return number


def _uniaxial_model(W: Any, modulus: float) -> tuple[Callable[[float], float], Callable[[float], float]]:
    """σ(α) and e(α) = W − σ on the uniaxial path, lambdified from a strain energy W (1.48)."""
    from ..constitutive import neo_hookean, numeric_uniaxial

    law, on_path = numeric_uniaxial(neo_hookean(modulus) if W is None else W)
    stress = lambdified(alpha, law, "math")
    eshelby = lambdified(alpha, on_path - law, "math")
    return (lambda a: float(stress(a))), (lambda a: float(eshelby(a)))


def material_point(
    law: str,
    control: str,
    *,
    target: float,
    k: float = 1.0,
    stretch: float | None = None,
    load: float | None = None,
    mu: float = 1.0,
    W: sp.Expr | None = None,
    g0: float = 1.0,
    target_rate: float = 1.0,
    passive_fraction: float = 0.0,
    passive_mu: float | None = None,
    times: Any = None,
    t_end: float = 20.0,
) -> MaterialPoint:
    """Simulate one growing material point under the growth law (1.50), Taber's or (1.51) (1.50a).

    G = diag(g, 1, 1), an incompressible isotropic solid with free lateral faces, A = diag(α, α^−½,
    α^−½). The growth ODE is integrated by scipy (DOP853); under load the elastic stretch solves the
    load balance by a bracketed root finder. This is the numeric twin of (1.50a)–(1.51f).

    Parameters
    ----------
    law : {"cauchy", "eshelby", "taber"}
        ġ = k (T11 − t*) g (1.50); ġ = k (E11 − e*) g (1.51); or Taber's ġ/g = k (T11 − t*),
        ṫ*/t* = b (T11 − t*) with b = ``target_rate`` (1.50d).
    control : {"displacement", "load"}
        Prescribe the total stretch λ = ``stretch`` or the axial Cauchy stress σ = ``load``.
    target : float
        t* (Cauchy), e* (Eshelby) or the initial t*₀ > 0 (Taber).
    k : float
        Rate constant; > 0 for the Cauchy and Taber laws, any non-zero real for Eshelby (k < 0 is
        the sign that matches (1.50), see (1.51d)).
    stretch, load : float
        λ > 0 for displacement control; σ for load control (the mean stress with a passive layer).
    mu : float
        Modulus of the neo-Hookean W = µ/2 (I1 − 3) used when ``W`` is not given; > 0.
    W : sympy.Expr, optional
        The user's strain energy in I1, I2 with numeric constants; its uniaxial law must increase.
    g0 : float
        Initial growth stretch, > 0.
    target_rate : float
        Taber's b (any real).
    passive_fraction : float
        Area fraction 1 − φ of a passive layer in parallel, in [0, 1); only with load control.
    passive_mu : float, optional
        The passive layer's neo-Hookean modulus (default ``mu``).
    times : array, optional
        Output times in (0, t_end], increasing; default 50 points up to ``t_end``.
    t_end : float
        Final time, > 0.

    Returns
    -------
    MaterialPoint
        The histories g, α, T11, E11 and the target at ``times``.

    Raises
    ------
    ValueError
        For an unknown law or control, a missing or out-of-range parameter (named), a W that is not
        a strain energy, or a load that no positive stretch carries.
    """
    if law not in LAWS:
        raise ValueError(f"parameter 'law' must be one of {', '.join(map(repr, LAWS))}; got {law!r}")
    if control not in CONTROLS:
        raise ValueError(
            f"parameter 'control' must be one of {', '.join(map(repr, CONTROLS))}; got {control!r}"
        )
    if law == "eshelby":
        rate = _finite("k", k)
        if rate == 0:
            raise ValueError("parameter 'k' must be non-zero for the Eshelby law; got 0")
    else:
        rate = _finite("k", k, 0.0)
    if law == "taber":
        start_target = _finite("target", target, 0.0)
    else:
        start_target = _finite("target", target)
    modulus = _finite("mu", mu, 0.0)
    start = _finite("g0", g0, 0.0)
    b = _finite("target_rate", target_rate)
    fraction = _finite("passive_fraction", passive_fraction, 0.0, 1.0, open_low=False)
    end = _finite("t_end", t_end, 0.0)
    if control == "displacement":
        if stretch is None:
            raise ValueError("parameter 'stretch' (λ > 0) is required for displacement control")
        if load is not None:
            raise ValueError("parameter 'load' is only for load control")
        if fraction:
            raise ValueError("parameter 'passive_fraction' needs load control (a shared load)")
        value = _finite("stretch", stretch, 0.0)
    else:
        if load is None:
            raise ValueError("parameter 'load' (the axial Cauchy stress) is required for load control")
        if stretch is not None:
            raise ValueError("parameter 'stretch' is only for displacement control")
        value = _finite("load", load)
    if not 1e-100 <= start <= 1e100:
        raise ValueError(f"parameter 'g0' must lie in [1e-100, 1e100]; got {g0!r}")
    if control == "displacement":
        if not value <= 1e100:
            raise ValueError(f"parameter 'stretch' must lie in (0, 1e100]; got {stretch!r}")
        if not 1e-50 <= value / start <= 1e50:
            raise ValueError(
                f"parameters 'stretch' and 'g0': the initial elastic stretch λ/g0 = {value / start:.3g} must "
                "lie in [1e-50, 1e50], where the stresses are finite"
            )
    if times is None:
        grid = np.linspace(end / 50, end, 50)
    else:
        try:
            grid = np.atleast_1d(np.asarray(times, dtype=float))
        except (TypeError, ValueError):
            raise ValueError("parameter 'times' must be an array of real numbers") from None
        if grid.size == 0:
            raise ValueError("parameter 'times' must hold at least one time")
        if grid.ndim != 1 or not np.all(np.isfinite(grid)) or np.any(grid <= 0) or np.any(np.diff(grid) <= 0):
            raise ValueError("parameter 'times' must be finite, positive and increasing")
        end = float(grid[-1])
    stress, eshelby = _uniaxial_model(W, modulus)
    if stress(1.0 - 1e-6) >= stress(1.0 + 1e-6):
        raise ValueError("parameter 'W': its uniaxial law must increase with the stretch")
    passive = None
    if fraction:
        passive_modulus = _finite("passive_mu", modulus if passive_mu is None else passive_mu, 0.0)
        passive = _uniaxial_model(None, passive_modulus)[0]
    model = _Point(stress, eshelby, passive=passive, fraction=1.0 - fraction)
    try:
        run = _simulate(model, law, control, value, (rate, b), start_target, start, grid, method="LSODA")
    except RuntimeError as error:  # the integrator gave up: say so in terms of the inputs
        raise ValueError(f"the growth ODE cannot be integrated for these parameters: {error}") from None
    return MaterialPoint(
        times=grid,
        growth=run["g"],
        elastic_stretch=run["alpha"],
        stress=run["stress"],
        eshelby=run["eshelby"],
        target=run["target"],
        law=law,
        control=control,
        escaped=run["escaped"],
    )
