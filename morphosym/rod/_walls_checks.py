"""The independent computations behind the checks of §1.2.4's homeostasis records (1.20)–(1.21e):
(1.20) integrated from γ(0) = 1 by SciPy, and the equilibria and their stability in mpmath."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import mpmath
import numpy as np

from .._derivation import Derivation
from .._numeric import invert_increasing as _invert_law
from .._numeric import solve_ivp_strict as _solve_ivp
from ._common import _neo_hookean, _neo_hookean_mp, _neo_hookean_root_mp


def _away_from_zero(q: float) -> float:
    # σ* = 0 makes α* = 1 and the sign claims degenerate: keep draws at |σ*/µ| ≥ 0.01.
    return q + math.copysign(0.01, q) if q != 0 else 0.01


def _homeostasis_numeric(
    sigma_star_: float, mu_: float, k_: float, horizon: float, method: str = "DOP853"
) -> Any:
    """(1.20) itself, in γ: ∂γ/∂t = kγ(σ − σ*), σ = µ(α² − 1/α) at α = 1/γ (walls), γ(0) = 1."""

    def rhs(_: float, y: np.ndarray) -> list[float]:
        return [k_ * y[0] * (float(_neo_hookean(1.0 / y[0], mu_)) - sigma_star_)]

    return _solve_ivp(rhs, (0.0, horizon), [1.0], dense_output=True, method=method)


def _relaxation_time(p: Mapping[str, float]) -> float:
    # a time over which the path has moved most of the way (rates scale with k µ (2 + |σ*/µ|))
    return 1.0 / (p["k"] * p["mu"] * (2.0 + abs(p["sigma_star_over_mu"])))


def _run_alpha_path(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    sigma_star_ = p["sigma_star_over_mu"] * p["mu"]
    horizon = 3.0 * _relaxation_time(p)
    times = np.linspace(0.0, horizon, 10)
    primitive = _homeostasis_numeric(sigma_star_, p["mu"], p["k"], horizon)
    derived = _solve_ivp(
        lambda _, y: [d.twin(alpha=y[0], sigma_star=sigma_star_, mu=p["mu"], k=p["k"])],
        (0.0, horizon),
        [1.0],
        t_eval=times,
    )
    return derived.y[0], 1.0 / primitive.sol(times)[0]


def _run_equilibrium_limit(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    sigma_star_ = p["sigma_star_over_mu"] * p["mu"]
    horizon = 40.0 / (p["k"] * p["mu"])
    solution = _homeostasis_numeric(sigma_star_, p["mu"], p["k"], horizon, method="Radau")
    return d.twin(sigma_star=sigma_star_, mu=p["mu"]), 1.0 / solution.y[0, -1]


def _run_equilibrium_mpmath(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    modulus = mpmath.mpf(p["mu"])
    target = mpmath.mpf(p["sigma_star_over_mu"]) * modulus
    return [d.twin.mp(sigma_star=target, mu=modulus)], [_neo_hookean_root_mp(target, modulus)]


def _run_equilibrium_side(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    q = _away_from_zero(p["sigma_star_over_mu"])
    sigma_star_ = q * p["mu"]
    horizon = 40.0 / (p["k"] * p["mu"])
    solution = _homeostasis_numeric(sigma_star_, p["mu"], p["k"], horizon, method="Radau")
    return d.twin(sigma_star=sigma_star_), np.sign(1.0 / solution.y[0, -1] - 1.0)


def _run_growth_direction(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    q = _away_from_zero(p["sigma_star_over_mu"])
    sigma_star_ = q * p["mu"]
    horizon = 3.0 * _relaxation_time({**p, "sigma_star_over_mu": q})
    solution = _homeostasis_numeric(sigma_star_, p["mu"], p["k"], horizon)
    growth = solution.sol(np.linspace(0.0, horizon, 25))[0]
    return np.full(24, d.twin(sigma_star=sigma_star_)), np.sign(np.diff(growth))


def _run_stability_mpmath(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    modulus, rate = mpmath.mpf(p["mu"]), mpmath.mpf(p["k"])
    target = mpmath.mpf(p["sigma_star_over_mu"]) * modulus
    root = _neo_hookean_root_mp(target, modulus)

    def growth_rhs(g: Any) -> Any:  # (1.20) in γ between walls
        return rate * g * (_neo_hookean_mp(1 / g, modulus) - target)

    eigenvalue = mpmath.diff(growth_rhs, 1 / root)
    return [d.twin.mp(k=rate, mu=modulus, alpha_star=root)], [eigenvalue]


def _mooney_uniaxial_mp(c1: Any, c2: Any) -> Callable[[Any], Any]:
    """σ(α) of a Mooney–Rivlin rod by virtual work, σ = α dW/dα along A = diag(α, α^−½, α^−½)."""

    def energy(x: Any) -> Any:
        return c1 * (x**2 + 2 / x - 3) + c2 * (2 * x + 1 / x**2 - 3)

    return lambda x: x * mpmath.diff(energy, x)


def _run_any_law_stability(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    c1, c2, rate = (mpmath.mpf(p[n]) for n in ("C1", "C2", "k"))
    law = _mooney_uniaxial_mp(c1, c2)
    target = mpmath.mpf(p["sigma_star_over_mu"]) * 2 * (c1 + c2)
    guess = _invert_law(lambda x: float(law(mpmath.mpf(x))), float(target))
    root = mpmath.findroot(lambda x: law(x) - target, mpmath.mpf(guess))

    def growth_rhs(g: Any) -> Any:  # (1.20) in γ between walls, α = 1/γ
        return rate * g * (law(1 / g) - target)

    eigenvalue = mpmath.diff(growth_rhs, 1 / root)
    return [d.twin.mp(k=rate, alpha_star=root, sigma_prime=mpmath.diff(law, root))], [eigenvalue]
