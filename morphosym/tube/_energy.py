"""An independent solution of the bilayer tube: minimise its discretised strain energy (T.1–T.7).

The energy per unit reference length and unit reference angle, Σ_layers µ ∫ W(I1, I2) J_G R dR (the
neo-Hookean W = (I1 − 3)/2 unless a layer's density is given: any W(I1, I2) of
:mod:`morphosym.constitutive`, as a function that takes complex numbers), by Gauss–Legendre
quadrature over each layer, with r(R) from the incompressibility constraint; its stationary points
in the unknowns (a, and λ for the free tube or κ for the opened ring) are the equilibria with
traction-free faces. The gradient is taken by complex steps (exact to rounding) and its root by a
bracketed or a Newton-type solver: no stress formula of the records is used.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
from scipy.optimize import brentq, fsolve

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(96)


def energy(
    a: complex,
    lam: complex,
    kappa: complex,
    radii: Sequence[float],
    growth: Sequence[Sequence[float]],
    moduli: Sequence[float],
    densities: Sequence[Callable[[complex, complex], complex]] | None = None,
) -> complex:
    """The strain energy of the tube per unit reference length and reference radian."""
    total = 0.0 + 0.0j
    start = a
    laws = densities if densities is not None else (_neo_hookean, _neo_hookean)
    for (low, high), (gr, gt, gz), modulus, law in zip(
        ((radii[0], radii[1]), (radii[1], radii[2])), growth, moduli, laws, strict=True
    ):
        jacobian = gr * gt * gz
        big = 0.5 * (high - low) * _NODES + 0.5 * (high + low)
        small = np.sqrt(start**2 + jacobian * (big**2 - low**2) / (kappa * lam))
        hoop = kappa * small / (gt * big)
        axial = lam / gz
        radial = 1.0 / (hoop * axial)
        i1 = radial**2 + hoop**2 + axial**2
        i2 = radial**2 * hoop**2 + hoop**2 * axial**2 + axial**2 * radial**2
        density = modulus * law(i1, i2)
        total = total + 0.5 * (high - low) * np.sum(_WEIGHTS * density * jacobian * big)
        start = np.sqrt(start**2 + jacobian * (high**2 - low**2) / (kappa * lam))
    return total


def _neo_hookean(i1: complex, i2: complex) -> complex:
    return 0.5 * (i1 - 3.0)


def _partial(index: int, x: Sequence[float], *args: object) -> float:
    step = 1e-30
    z = [complex(v) for v in x]
    z[index] += 1j * step
    return float(energy(*z, *args).imag / step)  # type: ignore[arg-type]


def inner_radius(
    radii: Sequence[float],
    growth: Sequence[Sequence[float]],
    moduli: Sequence[float],
    lam: float = 1.0,
    kappa: float = 1.0,
    densities: Sequence[Callable[[complex, complex], complex]] | None = None,
) -> float:
    """a at the energy's stationary point for fixed λ and κ (∂E/∂a = 0), by brentq."""

    def slope(a: float) -> float:
        return _partial(0, (a, lam, kappa), radii, growth, moduli, densities)

    low, high = 1e-6 * radii[0], 2.0 * radii[2]
    while not slope(low) < 0:  # a density with a bounded domain (Gent's): start where it is defined
        low *= 1.5
        if low > radii[2]:
            raise RuntimeError("the energy is undefined or rising at every inner radius tried")
    while slope(high) < 0:
        high *= 2.0
    return float(brentq(slope, low, high, xtol=1e-15 * radii[2], rtol=1e-15, maxiter=500))


def free_tube(
    radii: Sequence[float],
    growth: Sequence[Sequence[float]],
    moduli: Sequence[float],
    densities: Sequence[Callable[[complex, complex], complex]] | None = None,
) -> tuple[float, float]:
    """(a, λ) of the free tube: ∂E/∂a = ∂E/∂λ = 0."""
    start = (inner_radius(radii, growth, moduli, densities=densities), 1.0)

    def gradient(x: Sequence[float]) -> list[float]:
        return [
            _partial(0, (x[0], x[1], 1.0), radii, growth, moduli, densities),
            _partial(1, (x[0], x[1], 1.0), radii, growth, moduli, densities),
        ]

    solution, info, _, _ = fsolve(gradient, start, xtol=1e-15, full_output=True)
    if max(abs(v) for v in info["fvec"]) > 1e-12:
        raise RuntimeError("energy minimisation of the free tube did not converge")
    return float(solution[0]), float(solution[1])


def opened_ring(
    radii: Sequence[float],
    growth: Sequence[Sequence[float]],
    moduli: Sequence[float],
    densities: Sequence[Callable[[complex, complex], complex]] | None = None,
) -> tuple[float, float]:
    """(a, κ) of the ring cut open in plane strain: ∂E/∂a = ∂E/∂κ = 0."""

    def gradient(x: Sequence[float]) -> list[float]:
        return [
            _partial(0, (x[0], 1.0, x[1]), radii, growth, moduli, densities),
            _partial(2, (x[0], 1.0, x[1]), radii, growth, moduli, densities),
        ]

    start = (inner_radius(radii, growth, moduli, densities=densities), 1.0)
    best = None
    for guess in (1.0, 0.8, 0.6, 1.2):
        solution, info, _, _ = fsolve(gradient, (start[0], guess), xtol=1e-15, full_output=True)
        if max(abs(v) for v in info["fvec"]) < 1e-12 and solution[1] > 0:
            best = solution
            break
    if best is None:
        raise RuntimeError("energy minimisation of the opened ring did not converge")
    return float(best[0]), float(best[1])


def opening_angle(
    radii: Sequence[float], growth: Sequence[Sequence[float]], moduli: Sequence[float]
) -> float:
    """Φ = 2π(1 − κ) from the energy minimisation."""
    return 2 * math.pi * (1 - opened_ring(radii, growth, moduli)[1])
