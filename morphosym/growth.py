"""Growth laws of §1.3.4 on a material point: the Cauchy-stress law (1.50), Taber's law with an
evolving target stress, and the Eshelby-stress law (1.51).

The material point: an incompressible isotropic solid (neo-Hookean W = µ/2 (I1 − 3) unless a user
passes their own W), growth along one axis only, G = diag(g, 1, 1) (K = k e1⊗e1, the diagonal
and single-component case of Ambrosi and Guana), free lateral faces, so that A = diag(α, α^−½,
α^−½) with α = λ/g. Either the total stretch λ is prescribed (displacement control) or the axial
Cauchy stress T11 = σ (load control); optionally a passive layer (no growth) is glued in parallel,
sharing λ, and the load is carried by both.

The Eshelby stress is E := W 1 − Aᵀ P_r with the Piola stress P_r = ∂W/∂A − p A⁻ᵀ of the grown,
stress-free configuration (ρ_r = 1): Eshelby's energy-momentum tensor in the sign convention in
which E ≈ −T for small strains. For diagonal incompressible A, Aᵀ P_r = T, so E = W 1 − T exactly.

The independent checks simulate the growth ODE with scipy, the stresses evaluated from W by
complex-step derivatives of W(A) on 3×3 matrices, p from the lateral traction-free condition,
and the elastic stretch under load found by a bracketed root finder: never from the closed forms.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from ._derivation import Derivation, Step, chapter, definition
from ._derivation import sampled_check as _check
from ._derivation import unevaluated_eq as _eq
from ._numeric import Parameter
from ._numeric import invert_increasing as _invert_law
from ._numeric import solve_ivp_strict as _solve_ivp
from .symbols import (
    _symbol,
    alpha,
    k,
    lambda_,
    mu,
    omega,
    shown,
    sigma,
    sigma_star,
    t,
)

__all__ = ["MaterialPoint", "material_point"]

_INF = math.inf

# --- symbols of the material point -----------------------------------------------------------------
gamma = _symbol("g", r"g", "g", positive=True)  #: growth stretch of the material point, G = diag(g, 1, 1)
g_dot = _symbol("g_dot", r"\dot{g}", "ġ", real=True)  #: its rate
T11 = _symbol("T11", r"T_{11}", "T11", real=True)  #: the axial Cauchy stress
gamma_0 = _symbol("gamma_0", r"g_0", "g₀", positive=True)  #: initial growth stretch
gamma_inf = _symbol("gamma_inf", r"g_{\infty}", "g∞", positive=True)  #: growth stretch at t → ∞
sigma_inf = _symbol("sigma_inf", r"T_{11}(\infty)", "T11(∞)", real=True)  #: axial stress at t → ∞
sigma_star0 = _symbol("sigma_star0", r"t^{*}_0", "t*₀", positive=True)  #: initial target stress (Taber)
k_target = _symbol("k_target", r"b", "b", real=True)  #: rate of the target stress (Taber's 𝔹)
k_E = _symbol("k_E", r"k_E", "k_E", real=True)  #: rate constant of the Eshelby law (any sign)
e_star = _symbol("e_star", r"e^{*}", "e*", real=True)  #: homeostatic Eshelby stress E*11
conserved = _symbol("C_T", r"C_T", "C_T", real=True)  #: Taber's conserved quantity
phi_p = _symbol("phi_p", r"\phi", "φ", positive=True)  #: area fraction of the active layer
mu_p = _symbol("mu_p", r"\mu_p", "µ_p", positive=True)  #: modulus of the passive layer
load_bar = _symbol("sigma_bar", r"\bar{\sigma}", "σ̄", real=True)  #: mean axial stress carried by the layers
e_diff = _symbol("dE11", r"E_{11} - E^{*}_{11}", "E11 − E*11", real=True)
t_1, t_1s = _symbol("t1", "t_1", "t1", real=True), _symbol("t1_star", r"t^{*}_1", "t1*", real=True)
W_, W_s = _symbol("W", "W", "W", real=True), _symbol("W_star", r"W^{*}", "W*", real=True)
remainder = _symbol("R_E", r"R_E", "R", real=True)  #: (E − E*) + (T − T*) per diagonal entry
eps = sp.symbols("epsilon1:3", real=True)
eps_s = sp.symbols("epsilon1_star epsilon2_star", real=True)
_h = sp.Symbol("h", positive=True)

_NEO = mu * (alpha**2 - 1 / alpha)  # §1.2's uniaxial law, W = µ/2 (I1 − 3)
_NEO_ESHELBY = mu / 2 * (alpha**2 + 2 / alpha - 3) - _NEO  # E11 = W − T11 on the uniaxial path


@cache
def _root(stress: sp.Symbol, modulus: sp.Symbol = mu) -> sp.Basic:
    """The positive root α of µ(α² − 1/α) = stress: the verified closed form of (1.2b)."""
    return chapter["1.2b"].result.rhs.subs({sigma: stress, mu: modulus}, simultaneous=True)


# ======================================================================= the numerics (primitive)
def _complex_step_gradient(energy: Callable[[np.ndarray], Any], A: np.ndarray) -> np.ndarray:
    """∂W/∂A by complex steps (the nine perturbed matrices in one batch): exact to rounding for a W
    analytic in the entries of A."""
    step = 1e-30
    shifted = np.broadcast_to(A.astype(complex), (9, 3, 3)).copy()
    shifted.reshape(9, 9)[np.arange(9), np.arange(9)] += 1j * step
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
    A = np.diag([a, a**-0.5, a**-0.5])
    P = _complex_step_gradient(energy, A)  # ∂W/∂A
    S = P @ A.T
    p = S[1, 1]  # T22 = (∂W/∂A Aᵀ)22 − p = 0
    T11 = S[0, 0] - p
    P_r = P - p * np.linalg.inv(A).T
    E = float(energy(A).real) * np.eye(3) - A.T @ P_r
    return float(T11), float(E[0, 0])


@dataclass(frozen=True)
class _Point:
    """The material point's model: laws as callables of the elastic stretch."""

    stress: Callable[[float], float]
    eshelby: Callable[[float], float]
    passive: Callable[[float], float] | None = None
    fraction: float = 1.0  # area fraction of the active layer


def _elastic_stretch(model: _Point, control: str, value: float, g: float) -> float:
    """α of the active layer: λ/g under displacement; under load from the load balance (brentq)."""
    if control == "displacement":
        return value / g
    if model.passive is None:
        return _invert_law(model.stress, value)
    total = _invert_law(
        lambda lam: model.fraction * model.stress(lam / g) + (1 - model.fraction) * model.passive(lam), value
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
) -> dict[str, Any]:
    """The material point's growth ODE by solve_ivp: ġ = k (drive) g; Taber's ṫ* = b (T − t*) t*."""
    fixed = None
    if control == "load" and model.passive is None:  # the load alone fixes α
        fixed = _elastic_stretch(model, control, value, 1.0)

    def rhs(_: float, y: np.ndarray) -> list[float]:
        a = fixed if fixed is not None else _elastic_stretch(model, control, value, y[0])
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
    solution = _solve_ivp(
        rhs, (0.0, float(times[-1])), start, t_eval=times, dense_output=True, rtol=1e-11, events=escape
    )
    states = np.asarray(solution.y, dtype=float).reshape(len(start), -1)  # empty if it escaped early
    reached = states.shape[1]
    g = np.full(times.shape, np.nan)
    g[:reached] = states[0]
    a = np.array([_elastic_stretch(model, control, value, x) if np.isfinite(x) else np.nan for x in g])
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


# ======================================================================= (1.50) the Cauchy law
_Gd, _G, _T, _Ts, _K = (sp.MatrixSymbol(n, 3, 3) for n in ("Gdot", "G", "T", "T^*", "K"))
_LAW_STEP = Step(
    _eq(g_dot, k * (T11 - sigma_star) * gamma),
    "(1.50) on G = diag(g, 1, 1) with K = k e1⊗e1 (k > 0): ġ = k (T11 − t*) g",
    premise=True,
)
_KINEMATIC_STEP = Step(
    _eq(alpha, lambda_ / gamma),
    "A = F G⁻¹ with F11 = λ: the axial elastic stretch α = λ/g; free lateral faces",
    premise=True,
)


def _uniaxial_law_step() -> Step:
    from .constitutive import neo_hookean, uniaxial_stress

    return Step(
        _eq(uniaxial_stress(neo_hookean(mu)), _NEO),
        "T11 = µ(α² − 1/α) from (1.48) with W = µ/2 (I1 − 3), p from T22 = 0 (constitutive.uniaxial_stress)",
    )


@chapter.register("1.50")
def cauchy_growth_law() -> Derivation:
    """The Cauchy-stress growth law Ġ = K (T − T*) G (1.50)."""
    relation = _eq(_Gd, _K * (_T - _Ts) * _G)
    return definition(
        "1.50",
        "Growth driven by the Cauchy stress",
        "1.3.4",
        relation,
        "the growth law of Ramasubramanian and Taber (2008)",
        note="Stated. Its material-point consequences are (1.50a)–(1.50c); with an evolving target, "
        "Taber's law (1.50d)–(1.50g).",
        assumptions=("K a tensor of constant coefficients, T* the homeostatic stress.",),
    )


def _space_displacement() -> dict[str, tuple[float, float]]:
    return {"lambda": (0.5, 2.0), "sigma_star_over_mu": (-1.5, 2.0), "mu": (0.3, 3.0), "k": (0.2, 3.0)}


def _run_cauchy_equilibrium(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    target = p["sigma_star_over_mu"] * p["mu"]
    rate = p["k"] * p["mu"]  # the relaxation rate is about 3 k µ
    times = np.array([40.0 / rate])
    run = _simulate(
        _fd_point(p["mu"]), "cauchy", "displacement", p["lambda"], (p["k"], 0.0), target, 1.0, times
    )
    return d.twin(**{"lambda": p["lambda"]}, sigma_star=target, mu=p["mu"]), run["g"][-1]


def _stress_at_equilibrium(result: sp.Basic, printed: sp.Basic) -> bool:
    """The printed claim T11(∞) = t*: the law at α = λ/g∞ gives t*, at a few values (30 digits)."""
    for lam, target, modulus in (("1.3", "0.7", "2"), ("0.8", "-0.4", "0.5"), ("1", "3", "1.5")):
        lam, target, modulus = sp.Rational(lam), sp.Rational(target), sp.Rational(modulus)
        values = {lambda_: lam, sigma_star: target, mu: modulus}
        g_inf = sp.N(result.rhs.subs(values), 30)
        stress = _NEO.subs({alpha: lam / g_inf, mu: modulus})
        if abs(sp.N(stress - target, 30)) > 1e-20:
            return False
    return printed.rhs == sigma_star


@chapter.register("1.50a")
def cauchy_displacement_equilibrium() -> Derivation:
    """Displacement control: (1.50) brings the material point to g∞ = λ/α*(t*), T11 → t* (1.50a)."""
    root = _root(sigma_star)
    return Derivation(
        label="1.50a",
        title="Cauchy law, displacement control: homeostasis",
        section="1.3.4",
        assumptions=(
            "The material point: G = diag(g, 1, 1), incompressible neo-Hookean W = µ/2 (I1 − 3), free "
            "lateral faces, total stretch λ prescribed.",
        ),
        steps=(
            _LAW_STEP,
            _KINEMATIC_STEP,
            _uniaxial_law_step(),
            Step(
                _eq(sp.Symbol("alpha_eq"), sp.Symbol("alpha_eq")),
                "ġ = 0 with g > 0 exactly when µ(α² − 1/α) = t*: the unique positive root α*(t*) of (1.2b)",
                premise=True,
            ),
            Step(
                _eq(gamma_inf, lambda_ / root),
                "α = λ/g∞ = α*(t*)",
                solves=sp.Eq(lambda_ / gamma_inf, root),
            ),
        ),
        result=sp.Eq(gamma_inf, lambda_ / root),
        printed=sp.Eq(sigma_inf, sigma_star),
        verdict="agrees",
        agreement=_stress_at_equilibrium,
        note="The chapter (after Ambrosi and Guana) reports convergence to the homeostatic stress under "
        "displacement control: T11(∞) = t*, the printed form, holds at g∞ = λ/α*(t*) for every t*, and "
        "the state is attracting for every k > 0 (1.50b). This is the rod between walls of (1.21a) with "
        "λ = 1.",
        parameters=(
            Parameter(lambda_, 0, _INF, meaning="prescribed total stretch lambda > 0"),
            Parameter(sigma_star, meaning="homeostatic stress t* (any real)"),
            Parameter(mu, 0, _INF, meaning="modulus mu > 0"),
        ),
        checks=(
            _check(
                "solve_ivp of ġ = k(T11 − t*)g to 40/(kµ), T11 from complex-step ∂W/∂A of W(A) and p from "
                "T22 = 0, α = λ/g",
                _run_cauchy_equilibrium,
                _space_displacement(),
                tolerance=1e-8,
            ),
        ),
    )


def _run_cauchy_rate(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    target = p["sigma_star_over_mu"] * p["mu"]
    point = _fd_point(p["mu"])
    end = 1.0 / (p["k"] * p["mu"])
    run = _simulate(point, "cauchy", "displacement", p["lambda"], (p["k"], 0.0), target, 1.0, np.array([end]))
    offset = [abs(point.stress(p["lambda"] / x) - target) for x in (1.0, run["g"][-1])]
    reference = math.log(offset[1] / offset[0])
    closed = _along(run["sol"], 0.0, end, lambda y: d.twin(k=p["k"], mu=p["mu"], alpha=p["lambda"] / y[0]))
    return closed, reference


@chapter.register("1.50b")
def cauchy_displacement_rate() -> Derivation:
    """Along every path, d ln|T11 − t*|/dt = −k µ (2α² + 1/α) < 0: homeostasis attracts (1.50b)."""
    f = sp.Symbol("f", real=True)  # T11 − t*
    law_prime = sp.diff(_NEO, alpha)
    return Derivation(
        label="1.50b",
        title="Cauchy law, displacement control: the distance from homeostasis decays",
        section="1.3.4",
        assumptions=("The material point of (1.50a); k > 0.",),
        steps=(
            _LAW_STEP,
            _KINEMATIC_STEP,
            Step(
                _eq(sp.Symbol("alpha_dot"), -alpha * k * f),
                "α̇ = −λ ġ/g² = −α k f with f = T11 − t*",
                premise=True,
            ),
            Step(
                _eq(law_prime * (-alpha * k * f) / f, -k * mu * (2 * alpha**2 + 1 / alpha)),
                "ḟ = σ'(α) α̇, so ḟ/f = −k α σ'(α)",
            ),
        ),
        result=sp.Eq(omega, -k * mu * (2 * alpha**2 + 1 / alpha)),
        printed=sp.StrictLessThan(omega, 0),
        verdict="agrees",
        agreement=lambda res, prn: bool(res.rhs.is_negative),
        note="Exact, not linearised: |T11 − t*| decays monotonically at the rate ω(α(t)); at the "
        "equilibrium ω is the rate (1.21d) of the rod between walls.",
        parameters=(
            Parameter(k, 0, _INF, meaning="growth rate constant k > 0"),
            Parameter(mu, 0, _INF, meaning="modulus mu > 0"),
            Parameter(alpha, 0, _INF, meaning="elastic stretch alpha > 0"),
        ),
        checks=(
            _check(
                "solve_ivp of the material point; ln|T11 − t*| at the ends (complex-step stress) against "
                "∫ ω(α(t)) dt by Gauss-Legendre on the dense output",
                _run_cauchy_rate,
                _space_displacement(),
                tolerance=1e-8,
            ),
        ),
    )


def _run_cauchy_load(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    load = p["sigma_over_mu"] * p["mu"]
    target = p["sigma_star_over_mu"] * p["mu"]
    times = np.array([0.3, 1.0, 2.0]) / (p["k"] * p["mu"])
    run = _simulate(_fd_point(p["mu"]), "cauchy", "load", load, (p["k"], 0.0), target, p["g0"], times)
    closed = d.twin(gamma_0=p["g0"], k=p["k"], sigma=load, sigma_star=target, t=times)
    return closed, run["g"]


@chapter.register("1.50c")
def cauchy_load_growth() -> Derivation:
    """Load control: g = g₀ e^{k(σ − t*)t}, ever-growing for σ > t*, no attracting homeostasis (1.50c)."""
    g_t = sp.Function("g", positive=True)(t)
    law = sp.Eq(sp.Derivative(g_t, t), k * (sigma - sigma_star) * g_t)
    solution = gamma_0 * sp.exp(k * (sigma - sigma_star) * t)
    return Derivation(
        label="1.50c",
        title="Cauchy law, load control: exponential growth or decay",
        section="1.3.4",
        assumptions=("The material point of (1.50a), but the axial stress T11 = σ is prescribed.",),
        steps=(
            _LAW_STEP,
            Step(
                law,
                "T11 = σ whatever g (the load fixes α; growth only changes λ = α g)",
                premise=True,
            ),
            Step(
                sp.Eq(g_t, solution),
                "solve the linear ODE with g(0) = g₀",
                ode=(law, {g_t.subs(t, 0): gamma_0}),
            ),
        ),
        result=sp.Eq(gamma, solution),
        printed=sp.Eq(gamma, solution),
        verdict="agrees",
        note="The chapter reports an ever-growing body under prescribed load. Exactly: g grows without "
        "bound for σ > t*, resorbs to 0 for σ < t*, and is stationary only for σ = t* exactly, a state "
        "that no perturbation of the load returns to. A prescribed force instead of a Cauchy stress "
        "gives the same conclusion: the force also fixes α.",
        parameters=(
            Parameter(gamma_0, 0, _INF, meaning="initial growth stretch g0 > 0"),
            Parameter(k, 0, _INF, meaning="growth rate constant k > 0"),
            Parameter(sigma, meaning="prescribed axial stress sigma (any real)"),
            Parameter(sigma_star, meaning="homeostatic stress t* (any real)"),
            Parameter(t, 0, _INF, lower_open=False, meaning="time t >= 0"),
        ),
        checks=(
            _check(
                "solve_ivp of ġ = k(T11 − t*)g with α from T11(α) = σ by brentq at every step, complex-step "
                "stress",
                _run_cauchy_load,
                {
                    "sigma_over_mu": (-1.0, 2.0),
                    "sigma_star_over_mu": (-1.0, 2.0),
                    "mu": (0.3, 3.0),
                    "k": (0.2, 2.0),
                    "g0": (0.5, 2.0),
                },
                tolerance=1e-8,
            ),
        ),
    )


# ======================================================================= Taber's law
@chapter.register("1.50d")
def taber_law() -> Derivation:
    """Taber's law: Ġ G⁻¹ = 𝔸 (T − T*), Ṫ* (T*)⁻¹ = 𝔹 (T − T*), on the material point (1.50d)."""
    t_dot = _symbol("t_star_dot", r"\dot{t}^{*}", "ṫ*", real=True)
    relation = _eq(
        sp.Matrix([g_dot / gamma, t_dot / sigma_star]),
        sp.Matrix([k * (T11 - sigma_star), k_target * (T11 - sigma_star)]),
    )
    return definition(
        "1.50d",
        "Taber's law with an evolving target stress",
        "1.3.4",
        relation,
        "Taber (2008, 2009), on the material point",
        note="The extraction scrambles the second equation into '−1 Ṫ*(T*) = 𝔹(T − T*)'; read as "
        "Ṫ*(T*)⁻¹ = 𝔹(T − T*), the form that makes T* = T an equilibrium of both equations.",
        assumptions=(
            "𝔸, 𝔹 fourth-order tensors with constant entries; on the material point (G = diag(g, 1, 1), "
            "T*11 = t* > 0) they act as the scalars a = k and b.",
        ),
    )


_TABER_SPACE = {
    "lambda": (0.7, 1.6),
    "ts0_over_mu": (0.2, 2.0),
    "mu": (0.3, 3.0),
    "k": (0.2, 2.0),
    "b": (0.2, 2.0),
}


def _taber_run(p: Mapping[str, float], times: np.ndarray, control: str = "displacement", value: float = 0.0):
    target = p["ts0_over_mu"] * p["mu"]
    value = p["lambda"] if control == "displacement" else value
    return _simulate(_fd_point(p["mu"]), "taber", control, value, (p["k"], p["b"]), target, p["g0"], times)


def _run_taber_conserved(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    times = np.array([0.5, 2.0, 8.0]) / (p["k"] * p["mu"])
    run = _taber_run(p, times)
    reference = p["b"] * np.log(run["g"]) - p["k"] * np.log(run["target"])
    closed = d.twin(k=p["k"], k_target=p["b"], gamma_0=p["g0"], sigma_star0=p["ts0_over_mu"] * p["mu"])
    return np.full(times.shape, closed), reference


@chapter.register("1.50e")
def taber_conserved() -> Derivation:
    """Taber's law conserves b ln g − a ln t*, so its equilibria depend on T*(0) (1.50e)."""
    g_t, s_t = sp.Function("g", positive=True)(t), sp.Function("t^*", positive=True)(t)
    f = sp.Function("f", real=True)(t)  # T11 − t*, any material, any control
    quantity = k_target * sp.log(g_t) - k * sp.log(s_t)
    return Derivation(
        label="1.50e",
        title="Taber's law: a conserved quantity, and equilibria that remember T*(0)",
        section="1.3.4",
        assumptions=("(1.50d) on the material point, t* > 0; any material, any control.",),
        steps=(
            Step(
                _eq(
                    sp.diff(quantity, t).subs(
                        {sp.Derivative(g_t, t): k * f * g_t, sp.Derivative(s_t, t): k_target * f * s_t}
                    ),
                    0,
                ),
                "d/dt (b ln g − a ln t*) = b a f − a b f = 0 with ġ/g = a f, ṫ*/t* = b f",
            ),
            Step(
                _eq(conserved, k_target * sp.log(gamma_0) - k * sp.log(sigma_star0)),
                "so it keeps its initial value, g(0) = g₀, t*(0) = t*₀",
                premise=True,
            ),
        ),
        result=sp.Eq(conserved, k_target * sp.log(gamma_0) - k * sp.log(sigma_star0)),
        printed=sp.Eq(conserved, k_target * sp.log(gamma_0) - k * sp.log(sigma_star0)),
        verdict="agrees",
        note="The chapter's claim, that the equilibrium depends on the initial target T*(0), in one line: "
        "every equilibrium (T11 = t*) lies on the curve b ln g − a ln t* = b ln g₀ − a ln t*₀, which "
        "moves with t*₀. Under load it gives g∞ in closed form (1.50f); under displacement control "
        "g∞ solves µ(α² − 1/α) = t*₀ (g∞/g₀)^{b/a} with α = λ/g∞, a different g∞ for each t*₀.",
        parameters=(
            Parameter(k, 0, _INF, meaning="growth rate a > 0"),
            Parameter(k_target, meaning="target-stress rate b (any real)"),
            Parameter(gamma_0, 0, _INF, meaning="initial growth stretch g0 > 0"),
            Parameter(sigma_star0, 0, _INF, meaning="initial target stress t*0 > 0"),
        ),
        checks=(
            _check(
                "solve_ivp of Taber's material point under displacement control (complex-step stress); "
                "b ln g − a ln t* along the path",
                _run_taber_conserved,
                {**_TABER_SPACE, "g0": (0.5, 2.0)},
                tolerance=1e-9,
            ),
        ),
    )


def _run_taber_load(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    load = p["sigma_over_mu"] * p["mu"]
    times = np.array([60.0 / (p["b"] * min(load, p["ts0_over_mu"] * p["mu"]))])
    run = _taber_run(p, times, control="load", value=load)
    closed = d.twin(
        gamma_0=p["g0"], sigma=load, sigma_star0=p["ts0_over_mu"] * p["mu"], k=p["k"], k_target=p["b"]
    )
    return closed, run["g"][-1]


@chapter.register("1.50f")
def taber_load_equilibrium() -> Derivation:
    """Taber's law under load: t* → σ and g∞ = g₀ (σ/t*₀)^{a/b}, which depends on T*(0) (1.50f)."""
    relation = sp.Eq(gamma_inf, gamma_0 * (sigma / sigma_star0) ** (k / k_target))
    return Derivation(
        label="1.50f",
        title="Taber's law, load control: the equilibrium depends on the initial target",
        section="1.3.4",
        assumptions=("(1.50d) with T11 = σ > 0 prescribed, t*₀ > 0, b > 0 (so that t* → σ).",),
        steps=(
            Step(
                _eq(sp.Symbol("t_star_dot"), k_target * (sigma - sigma_star) * sigma_star),
                "under load ṫ* = b (σ − t*) t*: logistic, t* → σ for b > 0",
                premise=True,
            ),
            Step(
                _eq(
                    k_target * sp.log(gamma_inf) - k * sp.log(sigma),
                    k_target * sp.log(gamma_0) - k * sp.log(sigma_star0),
                ),
                "the conserved quantity (1.50e) at t = 0 and t → ∞",
                using=((gamma_inf, gamma_0 * (sigma / sigma_star0) ** (k / k_target)),),
                spot={sigma: (0.2, 3.0), sigma_star0: (0.2, 3.0)},
            ),
        ),
        result=relation,
        printed=relation,
        verdict="agrees",
        note="Growth stops (T = T* = σ) at a size set by t*₀: two tissues under the same load, differing "
        "only in their initial target, settle at different sizes, the chapter's objection to this model.",
        parameters=(
            Parameter(gamma_0, 0, _INF, meaning="initial growth stretch g0 > 0"),
            Parameter(sigma, 0, _INF, meaning="prescribed axial stress sigma > 0"),
            Parameter(sigma_star0, 0, _INF, meaning="initial target stress t*0 > 0"),
            Parameter(k, 0, _INF, meaning="growth rate a > 0"),
            Parameter(k_target, 0, _INF, meaning="target-stress rate b > 0"),
        ),
        checks=(
            _check(
                "solve_ivp of Taber's material point under load to late times (α by brentq on the "
                "complex-step stress)",
                _run_taber_load,
                # g∞/g₀ = (σ/t*₀)^{a/b} stays within a factor 10 (beyond 1000 the simulation stops)
                {
                    **_TABER_SPACE,
                    "k": (0.2, 1.0),
                    "b": (1.0, 2.0),
                    "sigma_over_mu": (0.2, 2.0),
                    "g0": (0.5, 2.0),
                },
                tolerance=1e-8,
            ),
        ),
    )


def _run_taber_rate(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    point = _fd_point(p["mu"])
    first = abs(point.stress(p["lambda"] / p["g0"]) - p["ts0_over_mu"] * p["mu"])
    # short of the finite-time blow-up of t* that a negative b can cause (rate about |b| (t* + |f|))
    end = 0.2 / (p["k"] * p["mu"] + abs(p["b"]) * (p["ts0_over_mu"] * p["mu"] + first))
    run = _taber_run(p, np.array([end]))
    last = abs(run["stress"][-1] - run["target"][-1])
    closed = _along(
        run["sol"],
        0.0,
        end,
        lambda y: d.twin(k=p["k"], k_target=p["b"], mu=p["mu"], alpha=p["lambda"] / y[0], sigma_star=y[1]),
    )
    return closed, math.log(last / first)


@chapter.register("1.50g")
def taber_rate() -> Derivation:
    """Taber's law, displacement control: d ln|T11 − t*|/dt = −(a µ(2α² + 1/α) + b t*) (1.50g)."""
    f = sp.Symbol("f", real=True)
    law_prime = sp.diff(_NEO, alpha)
    rate = -(k * mu * (2 * alpha**2 + 1 / alpha) + k_target * sigma_star)
    return Derivation(
        label="1.50g",
        title="Taber's law, displacement control: convergence or divergence",
        section="1.3.4",
        assumptions=("(1.50d) on the material point of (1.50a), λ prescribed.",),
        steps=(
            Step(
                _eq(sp.Symbol("f_dot"), law_prime * sp.Symbol("alpha_dot") - sp.Symbol("t_star_dot")),
                "f = T11 − t*: ḟ = σ'(α) α̇ − ṫ*",
                premise=True,
            ),
            Step(
                _eq((law_prime * (-alpha * k * f) - k_target * f * sigma_star) / f, rate),
                "α̇ = −α a f and ṫ* = b f t*, so ḟ/f = −(a α σ'(α) + b t*)",
            ),
        ),
        result=sp.Eq(omega, rate),
        printed=sp.Eq(omega, rate),
        verdict="agrees",
        note="The chapter's three outcomes: T and T* converge (ω < 0, e.g. a, b > 0 with t* > 0) to an "
        "equilibrium on the curve of (1.50e); or they diverge, when b t* < −a µ(2α² + 1/α) (a "
        "negative b, or a compressive target with b > 0). 'Converge to different values' does not "
        "occur on one material point (equilibria have T = T*); it needs several coupled parts, as "
        "in Taber's beams.",
        parameters=(
            Parameter(k, 0, _INF, meaning="growth rate a > 0"),
            Parameter(k_target, meaning="target-stress rate b (any real)"),
            Parameter(mu, 0, _INF, meaning="modulus mu > 0"),
            Parameter(alpha, 0, _INF, meaning="elastic stretch alpha > 0"),
            Parameter(sigma_star, meaning="current target stress t* (any real)"),
        ),
        checks=(
            _check(
                "solve_ivp of Taber's material point (complex-step stress); ln|T11 − t*| at the ends "
                "against ∫ ω(α(t), t*(t)) dt on the dense output",
                _run_taber_rate,
                {**_TABER_SPACE, "b": (-2.0, 2.0), "g0": (0.5, 2.0)},
                tolerance=1e-8,
            ),
        ),
    )


# ======================================================================= (1.51) the Eshelby law
_E, _Es, _P, _A = (sp.MatrixSymbol(n, 3, 3) for n in ("E", "E^*", "P_r", "A"))


@chapter.register("1.51")
def eshelby_growth_law() -> Derivation:
    """The Eshelby-stress growth law Ġ = K (E − E*) G (1.51)."""
    relation = _eq(_Gd, _K * (_E - _Es) * _G)
    return definition(
        "1.51",
        "Growth driven by the Eshelby stress",
        "1.3.4",
        relation,
        "the growth law of Ambrosi and Guana (2007)",
        note="Stated. The chapter does not define the Eshelby stress; (1.51a) does, with its sign.",
        assumptions=("K constant coefficients, E* the homeostatic Eshelby stress; E defined in (1.51a).",),
    )


@chapter.register("1.51a")
def eshelby_stress() -> Derivation:
    """The Eshelby stress E = W 1 − Aᵀ P_r, P_r = ∂W/∂A − p A⁻ᵀ (1.51a)."""
    W_A = sp.MatrixSymbol("W_A", 3, 3)
    relation = _eq(_E, W_ * sp.Identity(3) - _A.T * (W_A - sp.Symbol("p") * _A.inverse().T))
    return definition(
        "1.51a",
        "The Eshelby stress and its sign convention",
        "1.3.4",
        relation,
        "Eshelby's energy-momentum tensor, relative to the grown configuration",
        note="A definition the chapter leaves implicit. E = W 1 − M_r with the Mandel stress M_r = Aᵀ P_r "
        "of (1.61). Sign convention: Eshelby's original W 1 − Fᵀ P; some authors use the opposite sign "
        "(Aᵀ P_r − W 1), with which (1.51) and (1.50) agree with the same sign of K. With this one, "
        "E ≈ −T for small strains (1.51b, 1.51c): the chapter's 'coincides with (1.50) up to a sign'.",
        assumptions=(
            "W(A) per unit volume of the grown (stress-free) configuration, ρ_r = 1; P_r the first Piola "
            "stress relative to it, with the pressure p of incompressibility, so that T = P_r Aᵀ (J_A = 1).",
        ),
    )


def _run_eshelby_diagonal(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    rng = np.random.default_rng(int(1e6 * p["seed"]))
    energy = _mooney_energy(p["C1"], p["C2"])
    values = []
    for _ in range(2):  # the state and the homeostatic state
        s1, s2 = rng.uniform(0.6, 1.6, 2)
        A = np.diag([s1, s2, 1 / (s1 * s2)])
        pressure = rng.uniform(-2, 2)
        P_r = _complex_step_gradient(energy, A) - pressure * np.linalg.inv(A).T
        T = P_r @ A.T  # (1.48)
        E = float(energy(A).real) * np.eye(3) - A.T @ P_r  # (1.51a)
        values.append((T, E, float(energy(A).real)))
    (T, E, W), (Ts, Es, Ws) = values
    closed = [d.twin(t1=T[i, i], t1_star=Ts[i, i], W=W, W_star=Ws) for i in range(3)]
    return closed, [E[i, i] - Es[i, i] for i in range(3)]


@chapter.register("1.51b")
def eshelby_diagonal() -> Derivation:
    """Diagonal incompressible A: E − E* = −(T − T*) + (W − W*) 1, exactly (1.51b)."""
    stretches = sp.symbols("a1:3", positive=True)
    A = sp.diag(stretches[0], stretches[1], 1 / (stretches[0] * stretches[1]))
    T = sp.diag(*sp.symbols("T1:4", real=True))
    P_r = T * A.inv().T  # T = P_r Aᵀ
    return Derivation(
        label="1.51b",
        title="Eshelby against Cauchy stress for diagonal incompressible growth",
        section="1.3.4",
        assumptions=("(1.51a) with A and T diagonal (so G diagonal), J_A = 1; any isotropic W, any p.",),
        steps=(
            Step(_eq(A.det(), 1), "incompressible diagonal A"),
            Step(_eq(A.T * P_r, T), "Aᵀ P_r = Aᵀ T A⁻ᵀ = T: diagonal matrices commute"),
            Step(
                _eq(e_diff, (W_ - t_1) - (W_s - t_1s)),
                "so E = W 1 − T, entry by entry, at the state and at the homeostatic state",
                premise=True,
            ),
        ),
        result=sp.Eq(e_diff, -(t_1 - t_1s) + W_ - W_s),
        printed=sp.Eq(e_diff, -(t_1 - t_1s) + W_ - W_s),
        verdict="agrees",
        note="Exact for diagonal A; the remainder (W − W*) 1 is second order in the strains (1.51c). The "
        "same holds for every diagonal entry (the check tests all three).",
        parameters=(
            Parameter(t_1, meaning="T11 (any real)"),
            Parameter(t_1s, meaning="homeostatic T*11 (any real)"),
            Parameter(W_, meaning="strain energy W at the state"),
            Parameter(W_s, meaning="strain energy W* at the homeostatic state"),
        ),
        checks=(
            _check(
                "numpy: Mooney-Rivlin W(A), ∂W/∂A by complex steps at random diagonal incompressible A, A* "
                "and random pressures; E from its definition, T from (1.48)",
                _run_eshelby_diagonal,
                {"seed": (0.0, 1.0), "C1": (0.1, 2.0), "C2": (0.0, 1.0)},
                tolerance=1e-12,
            ),
        ),
    )


def _run_eshelby_small(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    import mpmath

    rng = np.random.default_rng(int(1e6 * p["seed"]))
    strains = [float(x) for x in rng.uniform(-1, 1, 4)]
    pressures = [float(x) for x in rng.uniform(-2, 2, 2)]
    with mpmath.workdps(80):  # R = O(h²) = 1e-30 out of terms O(1)
        c1, c2 = mpmath.mpf(p["C1"]), mpmath.mpf(p["C2"])
        h = mpmath.mpf(10) ** -15

        def energy(A: Any) -> Any:  # Mooney-Rivlin W(A), A an mpmath matrix
            B = A * A.T
            first = sum(B[i, i] for i in range(3))
            second = (first**2 - sum((B * B)[i, i] for i in range(3))) / 2
            return c1 * (first - 3) + c2 * (second - 3)

        def stresses(e1: Any, e2: Any, pressure: Any) -> tuple[Any, Any]:
            """E11 and T11 from their definitions (1.51a), (1.48): ∂W/∂A entry by entry."""
            A = mpmath.diag([1 + e1, 1 + e2, 1 / ((1 + e1) * (1 + e2))])
            grad = mpmath.matrix(3, 3)
            for i in range(3):
                for j in range(3):

                    def along(x: Any, i: int = i, j: int = j) -> Any:
                        shifted = A.copy()
                        shifted[i, j] += x
                        return energy(shifted)

                    grad[i, j] = mpmath.diff(along, 0)
            P_r = grad - pressure * (A**-1).T
            E = energy(A) * mpmath.eye(3) - A.T * P_r
            return E[0, 0], (P_r * A.T)[0, 0]

        E, T = stresses(h * strains[0], h * strains[1], pressures[0])
        E_s, T_s = stresses(h * strains[2], h * strains[3], pressures[1])
        reference = ((E - E_s) + (T - T_s)) / h**2  # R/h² from the definitions
        closed = d.twin.mp(
            mu=2 * (c1 + c2),
            epsilon1=strains[0],
            epsilon2=strains[1],
            epsilon1_star=strains[2],
            epsilon2_star=strains[3],
        )
    return closed, reference


@chapter.register("1.51c")
def eshelby_small_strain() -> Derivation:
    """Small strains: E − E* = −(T − T*) + O(ε²), remainder 2µ(ε1² + ε1ε2 + ε2²) − (…)* (1.51c)."""
    A = sp.diag(1 + _h * eps[0], 1 + _h * eps[1], 1 / ((1 + _h * eps[0]) * (1 + _h * eps[1])))
    B = A * A.T
    first = B.trace()
    energy = mu / 2 * (first - 3)
    quadratic = 2 * mu * (eps[0] ** 2 + eps[0] * eps[1] + eps[1] ** 2)
    quadratic_s = quadratic.subs({eps[0]: eps_s[0], eps[1]: eps_s[1]}, simultaneous=True)
    stress = mu * (B - B[2, 2] * sp.eye(3))  # (1.48), neo-Hookean, p fixed by T33 = 0
    return Derivation(
        label="1.51c",
        title="Small deformations: the Eshelby law is the Cauchy law with the opposite sign",
        section="1.3.4",
        assumptions=(
            "(1.51b); A = diag(1 + hε1, 1 + hε2, ·) incompressible, h → 0; neo-Hookean W = µ/2 (I1 − 3) "
            "for the expansion, µ the shear modulus (any isotropic W with µ = 2(W₁ + W₂) at I = 3 in "
            "the check).",
        ),
        steps=(
            Step(
                _eq(sp.series(energy, _h, 0, 3).removeO(), _h**2 * quadratic),
                "W = 2µ(ε1² + ε1ε2 + ε2²) h² + O(h³): no linear term (the stress-free state is a minimum)",
            ),
            Step(
                _eq(sp.series(stress[0, 0], _h, 0, 2).removeO(), 2 * mu * _h * (2 * eps[0] + eps[1])),
                "T11 = 2µ(2ε1 + ε2) h + O(h²) (T33 = 0): the stress is first order",
            ),
            Step(
                _eq(remainder, (W_ - W_s)),
                "R = (E − E*) + (T − T*) = (W − W*) by (1.51b)",
                premise=True,
            ),
        ),
        result=sp.Eq(remainder / _h**2, quadratic - quadratic_s),
        printed=sp.Eq(remainder / _h**2, quadratic - quadratic_s),
        verdict="agrees",
        note="So E − E* = −(T − T*) + O(h²) while T − T* = O(h): to first order (1.51) is (1.50) with K "
        "replaced by −K, the chapter's 'up to a sign' (Ambrosi and Guana). The remainder is second "
        "order, relative size O(h), and does not vanish in general (for W ≠ W*). The sign matters: "
        "with the same K the two laws have opposite stability (1.50b, 1.51d).",
        parameters=(
            Parameter(mu, 0, _INF, meaning="shear modulus mu > 0"),
            *(Parameter(s, meaning=f"strain {s.name} (any real)") for s in (*eps, *eps_s)),
        ),
        checks=(
            _check(
                "mpmath at 80 digits: (E − E*) + (T − T*) of a Mooney-Rivlin solid from the definitions "
                "(1.51a), (1.48), ∂W/∂A by mpmath.diff, random pressures, strains h ε with h = 1e-15, "
                "over h², µ = 2(C1 + C2)",
                _run_eshelby_small,
                {"seed": (0.0, 1.0), "C1": (0.1, 2.0), "C2": (0.0, 1.0)},
                tolerance=1e-12,
                precision="mpmath",
            ),
        ),
    )


def _run_eshelby_rate(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    point = _fd_point(p["mu"])
    rate = math.copysign(p["k_abs"], p["k_sign"])
    target = p["e_star_over_mu"] * p["mu"]
    if abs(point.eshelby(p["lambda"]) - target) < 1e-3 * p["mu"]:  # not at the equilibrium itself
        target -= 0.1 * p["mu"]
    end = 0.3 / (p["k_abs"] * p["mu"])
    run = _simulate(point, "eshelby", "displacement", p["lambda"], (rate, 0.0), target, 1.0, np.array([end]))
    # the unstable sign runs away in finite time: stop well before, while g is within a factor 2
    while run["escaped"] is not None or not 0.5 < run["g"][-1] < 2.0:
        end = 0.5 * (run["escaped"] or end)
        run = _simulate(
            point, "eshelby", "displacement", p["lambda"], (rate, 0.0), target, 1.0, np.array([end])
        )
    offsets = [abs(point.eshelby(p["lambda"] / x) - target) for x in (1.0, run["g"][-1])]
    closed = _along(run["sol"], 0.0, end, lambda y: d.twin(k_E=rate, mu=p["mu"], alpha=p["lambda"] / y[0]))
    return closed, math.log(offsets[1] / offsets[0])


@chapter.register("1.51d")
def eshelby_displacement_rate() -> Derivation:
    """Displacement control, (1.51): d ln|E11 − e*|/dt = k_E µ(α² + 2/α), stable only for k_E < 0 (1.51d)."""
    f = sp.Symbol("f", real=True)
    return Derivation(
        label="1.51d",
        title="Eshelby law, displacement control: homeostasis attracts only with the opposite sign of K",
        section="1.3.4",
        assumptions=(
            "The material point of (1.50a) with ġ = k_E (E11 − e*) g, K = k_E e1⊗e1, λ prescribed.",
        ),
        steps=(
            Step(
                _eq(mu / 2 * (alpha**2 + 2 / alpha - 3) - _NEO, _NEO_ESHELBY),
                "E11 = W − T11 (1.51b) on the uniaxial path, W = µ/2 (α² + 2/α − 3)",
            ),
            Step(
                _eq(sp.diff(_NEO_ESHELBY, alpha) * (-alpha * k_E * f) / f, k_E * mu * (alpha**2 + 2 / alpha)),
                "α̇ = −α k_E f with f = E11 − e*, so ḟ/f = −k_E α e'(α), and e'(α) = −µ(α + 2/α²) < 0",
            ),
        ),
        result=sp.Eq(omega, k_E * mu * (alpha**2 + 2 / alpha)),
        printed=sp.StrictLessThan(omega, 0),
        verdict="agrees",
        agreement=lambda res, prn: bool(res.rhs.subs(k_E, -k).is_negative),
        note="The chapter reports convergence to homeostasis under displacement control. That holds for "
        "k_E < 0, the sign that makes (1.51) ≈ (1.50) with k > 0 (1.51c); with k_E > 0 the homeostatic "
        "state repels (the Eshelby stress grows with g, where the Cauchy stress falls). At α = 1 the "
        "two rates agree to first order: 3k_E µ against −3kµ.",
        parameters=(
            Parameter(k_E, meaning="Eshelby rate constant k_E (any real)"),
            Parameter(mu, 0, _INF, meaning="modulus mu > 0"),
            Parameter(alpha, 0, _INF, meaning="elastic stretch alpha > 0"),
        ),
        checks=(
            _check(
                "solve_ivp of ġ = k_E(E11 − e*)g with E11 from its definition by complex-step ∂W/∂A; "
                "ln|E11 − e*| at the ends against ∫ ω(α(t)) dt",
                _run_eshelby_rate,
                {
                    "lambda": (0.7, 1.5),
                    "e_star_over_mu": (-1.0, 1.0),
                    "mu": (0.3, 3.0),
                    "k_abs": (0.2, 2.0),
                    "k_sign": (-1.0, 1.0),
                },
                tolerance=1e-8,
            ),
        ),
    )


def _run_eshelby_load(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    from .rod import neo_hookean_stretch

    load, target = p["sigma_over_mu"] * p["mu"], p["e_star_over_mu"] * p["mu"]
    rate = math.copysign(p["k_abs"], p["k_sign"])
    times = np.array([0.3, 1.0]) / (p["k_abs"] * p["mu"])
    run = _simulate(_fd_point(p["mu"]), "eshelby", "load", load, (rate, 0.0), target, p["g0"], times)
    a = neo_hookean_stretch(load, p["mu"])
    closed = d.twin(gamma_0=p["g0"], k_E=rate, mu=p["mu"], alpha=a, e_star=target, t=times)
    return closed, run["g"]


@chapter.register("1.51e")
def eshelby_load_growth() -> Derivation:
    """Load control, (1.51): g = g₀ exp(k_E (e(α) − e*) t), α fixed by the load: no homeostasis (1.51e)."""
    g_t = sp.Function("g", positive=True)(t)
    drive = _NEO_ESHELBY - e_star
    law = sp.Eq(sp.Derivative(g_t, t), k_E * drive * g_t)
    solution = gamma_0 * sp.exp(k_E * drive * t)
    return Derivation(
        label="1.51e",
        title="Eshelby law, load control: ever-growing or vanishing",
        section="1.3.4",
        assumptions=("The material point of (1.51d), but T11 = σ prescribed: α = α(σ) is constant.",),
        steps=(
            Step(law, "E11 = e(α) is fixed with α by the load", premise=True),
            Step(sp.Eq(g_t, solution), "the linear ODE with g(0) = g₀", ode=(law, {g_t.subs(t, 0): gamma_0})),
        ),
        result=sp.Eq(gamma, solution),
        printed=sp.Eq(gamma, solution),
        verdict="agrees",
        note="The chapter's divergent (ever-growing) case under prescribed load: unless e(α(σ)) = e* "
        "exactly, g grows or resorbs exponentially, for either sign of k_E.",
        parameters=(
            Parameter(gamma_0, 0, _INF, meaning="initial growth stretch g0 > 0"),
            Parameter(k_E, meaning="Eshelby rate constant k_E (any real)"),
            Parameter(mu, 0, _INF, meaning="modulus mu > 0"),
            Parameter(alpha, 0, _INF, meaning="elastic stretch alpha > 0 set by the load"),
            Parameter(e_star, meaning="homeostatic Eshelby stress e* (any real)"),
            Parameter(t, 0, _INF, lower_open=False, meaning="time t >= 0"),
        ),
        checks=(
            _check(
                "solve_ivp of ġ = k_E(E11 − e*)g, α from T11(α) = σ by brentq and E11 from its definition "
                "(complex steps); α for the closed form from (1.2b)",
                _run_eshelby_load,
                {
                    "sigma_over_mu": (-0.8, 2.0),
                    "e_star_over_mu": (-1.0, 1.0),
                    "mu": (0.3, 3.0),
                    "k_abs": (0.2, 2.0),
                    "k_sign": (-1.0, 1.0),
                    "g0": (0.5, 2.0),
                },
                tolerance=1e-8,
            ),
        ),
    )


def _run_layers(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    energy_a, energy_p = _neo_energy(p["mu"]), _neo_energy(p["mu_p"])
    model = _Point(
        lambda a: _uniaxial_numeric(energy_a, a)[0],
        lambda a: _uniaxial_numeric(energy_a, a)[1],
        passive=lambda a: _uniaxial_numeric(energy_p, a)[0],
        fraction=p["phi"],
    )
    load, target = p["sigma_bar_over_mu"] * p["mu"], p["sigma_star_over_mu"] * p["mu"]
    times = np.array([60.0 / (p["k"] * p["mu"])])
    run = _simulate(model, "cauchy", "load", load, (p["k"], 0.0), target, 1.0, times)
    closed = d.twin(sigma_bar=load, sigma_star=target, phi_p=p["phi"], mu=p["mu"], mu_p=p["mu_p"])
    return closed, run["g"][-1]


@chapter.register("1.51f")
def passive_layer_equilibrium() -> Derivation:
    """A passive layer in parallel restores homeostasis under load: g∞ = λ∞/α*(t*) (1.51f)."""
    passive_stretch = _root((load_bar - phi_p * sigma_star) / (1 - phi_p), mu_p)
    active = _root(sigma_star)
    lam = sp.Symbol("lambda_inf", positive=True)
    return Derivation(
        label="1.51f",
        title="An active and a passive layer in parallel under load: homeostasis is reached",
        section="1.3.4",
        assumptions=(
            "An active layer (area fraction φ, modulus µ, ġ = k(T11 − t*)g) glued to a passive one "
            "(1 − φ, µ_p, no growth), sharing the total stretch λ; the mean stress φ T_a + (1 − φ) T_p = "
            "σ̄ prescribed. Neo-Hookean layers.",
        ),
        steps=(
            Step(
                _eq(sp.Symbol("equilibrium"), sp.Symbol("equilibrium")),
                "at equilibrium T_a = t*, so the passive layer carries (σ̄ − φ t*)/(1 − φ) at the stretch λ∞",
                premise=True,
            ),
            Step(
                _eq(lam, passive_stretch),
                "λ∞ is the neo-Hookean root (1.2b) for that stress and µ_p",
                premise=True,
            ),
            Step(
                _eq(gamma_inf, lam / active),
                "the active layer's elastic stretch λ∞/g∞ = α*(t*)",
                solves=sp.Eq(lam / gamma_inf, active),
            ),
        ),
        result=sp.Eq(gamma_inf, passive_stretch / active),
        printed=sp.Eq(gamma_inf, passive_stretch / active),
        display=sp.Eq(
            gamma_inf,
            shown(
                "layers_51f",
                r"\frac{\alpha_{\mu_p}\big((\bar{\sigma} - \phi\, t^{*})/(1 - \phi)\big)}"
                r"{\alpha_{\mu}(t^{*})},\quad \alpha_{\mu}(s) \text{ the positive root of }"
                r" \mu(\alpha^2 - 1/\alpha) = s \text{ (1.2b)}",
                "α_µp((σ̄ − φ t*)/(1 − φ)) / α_µ(t*)",
            ),
        ),
        verdict="agrees",
        note="The chapter reports (after Ambrosi and Guana) that passive layers make homeostasis reachable "
        "under prescribed load. The reason: the load is shared, so when the active layer grows it "
        "unloads itself (T_a falls with g at fixed σ̄), as under displacement control. Checked here for "
        "the Cauchy law; the public material_point also runs the Eshelby law with a passive layer (a "
        "test shows convergence for k_E < 0).",
        parameters=(
            Parameter(load_bar, meaning="mean prescribed stress sigma_bar (any real)"),
            Parameter(sigma_star, meaning="homeostatic stress t* (any real)"),
            Parameter(phi_p, 0, 1, meaning="active area fraction 0 < phi < 1"),
            Parameter(mu, 0, _INF, meaning="active modulus mu > 0"),
            Parameter(mu_p, 0, _INF, meaning="passive modulus mu_p > 0"),
        ),
        checks=(
            _check(
                "solve_ivp of the active layer's ġ = k(T_a − t*)g with λ from the load balance by brentq at "
                "every step (complex-step stresses), to late times",
                _run_layers,
                {
                    "sigma_bar_over_mu": (-0.5, 1.5),
                    "sigma_star_over_mu": (-0.5, 1.0),
                    "phi": (0.2, 0.8),
                    "mu": (0.3, 3.0),
                    "mu_p": (0.3, 3.0),
                    "k": (0.3, 2.0),
                },
                tolerance=1e-8,
            ),
        ),
    )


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
        """|driving stress − target|: E11 − e* for the Eshelby law, T11 − t* otherwise."""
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
    from .constitutive import neo_hookean, numeric_uniaxial

    law, on_path = numeric_uniaxial(neo_hookean(modulus) if W is None else W)
    stress = sp.lambdify(alpha, law, "math")
    eshelby = sp.lambdify(alpha, on_path - law, "math")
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
    if times is None:
        grid = np.linspace(end / 50, end, 50)
    else:
        grid = np.atleast_1d(np.asarray(times, dtype=float))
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
    run = _simulate(model, law, control, value, (rate, b), start_target, start, grid)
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
