"""The independent process model behind the Coleman–Noll checks (§1.3.5): a compressible neo-Hookean
solid with thermal terms and random constants, evaluated along the chapter's own process (1.58) at 30
digits with mpmath, every rate a derivative in time along the process (``mpmath.diff``), every partial
derivative taken separately: the chain rule and the regrouping it checks are never used."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import mpmath
import numpy as np
import sympy as sp


class _Process:
    """A thermoelastic free energy and the process (1.58) through a random state, at 30 digits.

    Ψ(A, θ, g) = µ/2 (|A|² − 3) − µ ln J + λ/2 ln² J + c (θ − θr − θ ln(θ/θr)) − β (θ − θr) ln J
    + κ |g|² (κ = 0 for a material that obeys (1.60)), per unit mass of the grown configuration, ρ_r
    = 1 unless drawn; g = ∇θ. A(t) = A + t Ȧ, G(t) = G + t Ġ, θ(t) = θ + t θ̇ and ∇θ(t) = g + t ġ at
    the point X0 (t0 = 0).
    """

    def __init__(self, p: Mapping[str, float], gradient_energy: bool = False) -> None:
        rng = np.random.default_rng(int(1e6 * p["seed"]))
        self.mu, self.lam, self.c, self.beta = (mpmath.mpf(float(x)) for x in rng.uniform(0.3, 2.0, 4))
        self.theta_r = mpmath.mpf(float(rng.uniform(0.5, 2.0)))
        self.kappa = mpmath.mpf(float(rng.uniform(0.1, 1.0))) if gradient_energy else mpmath.mpf(0)
        self.rho_r = mpmath.mpf(float(rng.uniform(0.5, 2.0)))

        def matrix(scale: float) -> mpmath.matrix:
            return mpmath.matrix(
                [[mpmath.mpf(float(x)) for x in row] for row in rng.uniform(-scale, scale, (3, 3))]
            )

        self.A = mpmath.eye(3) + matrix(0.25)
        self.A_dot = matrix(1.0)
        self.G = mpmath.eye(3) + matrix(0.25)
        self.G_dot = matrix(1.0)
        self.theta = mpmath.mpf(float(rng.uniform(0.5, 2.0)))
        self.theta_dot = mpmath.mpf(float(rng.uniform(-1.0, 1.0)))
        self.g = [mpmath.mpf(float(x)) for x in rng.uniform(-1.0, 1.0, 3)]
        self.g_dot = [mpmath.mpf(float(x)) for x in rng.uniform(-1.0, 1.0, 3)]
        self.q = [mpmath.mpf(float(x)) for x in rng.uniform(-1.0, 1.0, 3)]
        self.T = matrix(1.0)  # a trial Cauchy stress (any; (1.60) fixes it where used)
        self.eta = mpmath.mpf(float(rng.uniform(-1.0, 1.0)))
        self.eta_bar = mpmath.mpf(float(rng.uniform(-1.0, 1.0)))

    # -- the free energy and its partial derivatives
    def psi(self, A: mpmath.matrix, theta_: Any, g: list[Any]) -> Any:
        J_ = mpmath.det(A)
        first = sum(A[i, j] ** 2 for i in range(3) for j in range(3))
        log_j = mpmath.log(J_)
        return (
            self.mu / 2 * (first - 3)
            - self.mu * log_j
            + self.lam / 2 * log_j**2
            + self.c * (theta_ - self.theta_r - theta_ * mpmath.log(theta_ / self.theta_r))
            - self.beta * (theta_ - self.theta_r) * log_j
            + self.kappa * sum(x**2 for x in g)
        )

    def _flat(self, x: list[Any]) -> Any:
        return self.psi(_matrix(x[:9]), x[9], list(x[10:]))

    def partials(self) -> tuple[mpmath.matrix, Any, list[Any]]:
        """∂Ψ/∂A, ∂Ψ/∂θ, ∂Ψ/∂g at the state, each by its own mpmath.diff."""
        point = [self.A[i, j] for i in range(3) for j in range(3)] + [self.theta] + list(self.g)

        def partial(index: int) -> Any:
            def along(h: Any) -> Any:
                shifted = list(point)
                shifted[index] += h
                return self._flat(shifted)

            return mpmath.diff(along, 0)

        grads = [partial(i) for i in range(13)]
        return _matrix(grads[:9]), grads[9], grads[10:]

    # -- the process and its rates
    def at(self, time: Any) -> tuple[mpmath.matrix, mpmath.matrix, Any, list[Any]]:
        return (
            self.A + time * self.A_dot,
            self.G + time * self.G_dot,
            self.theta + time * self.theta_dot,
            [x + time * y for x, y in zip(self.g, self.g_dot, strict=True)],
        )

    def psi_rate(self) -> Any:
        """ψ̇ at t0: d/dt Ψ(A(t), θ(t), ∇θ(t)) by mpmath.diff along the process."""
        return mpmath.diff(lambda time: self.psi(self.at(time)[0], self.at(time)[2], self.at(time)[3]), 0)

    def velocity_gradient(self) -> mpmath.matrix:
        """Ḟ F⁻¹ with Ḟ = d/dt (A(t) G(t)) by mpmath.diff, entry by entry."""
        F = self.A * self.G
        F_dot = mpmath.matrix(3, 3)
        for i in range(3):
            for j in range(3):
                F_dot[i, j] = mpmath.diff(
                    lambda time, i=i, j=j: (self.at(time)[0] * self.at(time)[1])[i, j], 0
                )
        return F_dot * F**-1

    def growth_gradient(self) -> mpmath.matrix:
        return self.G_dot * self.G**-1

    def slack_53_over_JG(self, T: mpmath.matrix, eta_: Any, q_grad: Any, psi_dot_: Any) -> Any:
        """The slack of (1.53) divided by J_G, from its primitive pieces: J = det F, ρ J = ρ_r J_G."""
        J_A_ = mpmath.det(self.A)
        J_ = mpmath.det(self.A * self.G)
        J_G_ = J_ / J_A_
        rho = self.rho_r / J_A_
        power = _ddot(T, self.velocity_gradient())
        right = J_ * (power - rho * self.theta_dot * eta_ - q_grad / self.theta + self.eta_bar)
        return (right - J_ * rho * psi_dot_) / J_G_

    def coleman_noll_stress(self) -> mpmath.matrix:
        """T from (1.60): J_A T A⁻ᵀ = ρ_r ∂Ψ/∂A."""
        P_r = self.rho_r * self.partials()[0]
        return P_r * self.A.T / mpmath.det(self.A)

    def make_admissible(self, viscous: bool, isothermal: bool = False) -> Any:
        """Turn the state into one of an admissible material; return its dissipation (>= 0).

        The material obeys (1.60) for η (η = −∂Ψ/∂θ) and adds to the Coleman-Noll stress a viscous
        one, T = T_CN + 2ν sym(Ȧ A⁻¹) (ν = 0 unless ``viscous``); heat flows by Fourier's law q = −k
        ∇θ, k > 0; growth follows Ġ G⁻¹ = c M_r with c > 0 and the Mandel stress M_r = J_A Aᵀ T A⁻ᵀ;
        the non-compliant entropy source is η̄ > 0. Its dissipation per unit grown volume, the slack
        of (1.53)/J_G, is then known term by term and non-negative:
        2ν J_A |sym(Ȧ A⁻¹)|² + c |M_r|² + J_A k |∇θ|²/θ + J_A η̄.
        """
        rng = np.random.default_rng(int(1e6 * float(self.theta_r)))
        viscosity = mpmath.mpf(float(rng.uniform(0.2, 2.0))) if viscous else mpmath.mpf(0)
        conductivity, rate = (mpmath.mpf(float(x)) for x in rng.uniform(0.2, 2.0, 2))
        self.kappa = mpmath.mpf(0)
        if isothermal:
            self.g = [mpmath.mpf(0)] * 3
        self.eta = -self.partials()[1]
        rate_A = self.A_dot * self.A**-1
        symmetric = (rate_A + rate_A.T) / 2
        self.T = self.coleman_noll_stress() + 2 * viscosity * symmetric
        J_A_ = mpmath.det(self.A)
        mandel = J_A_ * self.A.T * self.T * (self.A**-1).T
        self.G_dot = rate * mandel * self.G
        self.q = [-conductivity * x for x in self.g]
        self.eta_bar = mpmath.mpf(float(rng.uniform(0.05, 1.0)))
        return (
            2 * viscosity * J_A_ * _ddot(symmetric, symmetric)
            + rate * _ddot(mandel, mandel)
            + J_A_ * conductivity * sum(x**2 for x in self.g) / self.theta
            + J_A_ * self.eta_bar
        )

    def q_grad(self) -> Any:
        return sum(x * y for x, y in zip(self.q, self.g, strict=True))


def _matrix(values: list[Any]) -> mpmath.matrix:
    out = mpmath.matrix(3, 3)
    for index, value in enumerate(values):
        out[index // 3, index % 3] = value
    return out


def _ddot(left: mpmath.matrix, right: mpmath.matrix) -> Any:
    return sum(left[i, j] * right[i, j] for i in range(3) for j in range(3))


def _names(symbols: tuple[sp.Symbol, ...], matrix: mpmath.matrix) -> dict[str, Any]:
    return {s.name: matrix[i // 3, i % 3] for i, s in enumerate(symbols)}


_PROCESS_SPACE = {"seed": (0.0, 1.0)}
