"""Growth as a felupe user material (1.35, 1.48): the elastic energy evaluated at A = F G⁻¹.

P = J_G ∂W/∂A G⁻ᵀ and the consistent tangent ∂P/∂F = J_G (∂²W/∂A∂A)(G⁻ᵀ, G⁻ᵀ), for any felupe
material W (its gradient and hessian in A), with G uniform or given at every quadrature point (a
growth tensor in a rotating frame, as in the tube). Three elastic parts are built here: felupe's
nearly incompressible neo-Hookean, any strain energy W(I1, I2) of :mod:`morphosym.constitutive`
(differentiated by tensortrax, felupe's automatic differentiation), and small-strain Hooke with
the growth as an eigenstrain. For bodies whose deformation is not homogeneous, a mixed (u, p, J̄)
form with a cell-wise pressure avoids volumetric locking (:func:`growth_mixed`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import sympy as sp

from .._numeric import lambdified
from .._numeric import positive_number as _positive

__all__ = [
    "FEMissing",
    "energy_material",
    "grow",
    "growth_material",
    "growth_mixed",
    "small_strain_material",
]

#: the least ratio K/µ accepted: below it the body is not nearly incompressible
MIN_BULK_RATIO = 100.0
#: the largest ratio K/µ accepted: above it Newton's residual cannot be resolved in double precision
MAX_BULK_RATIO = 1e8


class NotConverged(ValueError):
    """felupe's Newton solver did not converge for these inputs (the message names them)."""


class FEMissing(ImportError):
    """felupe is not installed: ``pip install -e ".[fe]"``."""


def felupe() -> Any:
    """felupe, or :class:`FEMissing` naming the extra to install."""
    try:
        import felupe as fem
    except ImportError as error:  # pragma: no cover - exercised where felupe is absent
        raise FEMissing('the FE benchmarks need felupe: pip install -e ".[fe]"') from error
    return fem


def _bulk(mu: float, bulk: Any) -> float:
    value = _positive("bulk", bulk)
    if not MIN_BULK_RATIO * mu <= value <= MAX_BULK_RATIO * mu:
        raise ValueError(
            f"bulk must be at least {MIN_BULK_RATIO:g} mu (nearly incompressible) and at most "
            f"{MAX_BULK_RATIO:g} mu (Newton's residual in double precision), got bulk={bulk!r}, mu={mu!r}"
        )
    return value


def real_number(name: str, value: Any) -> float:
    """``value`` as a finite real float, or a ValueError naming ``name``."""
    try:
        number = float(value)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be a finite real number, got {value!r}") from error
    if not math.isfinite(number):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    return number


def count(name: str, value: Any, least: int) -> int:
    """``value`` as an integer >= ``least`` (not a bool), or a ValueError naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < least:
        raise ValueError(f"{name} must be an integer >= {least}, got {value!r}")
    return int(value)


def growth_tensor(growth: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``growth`` validated: G (3×3, or 3×3×points×cells), G⁻¹ and J_G = det G > 0 (1.35).

    Parameters
    ----------
    growth : array
        The growth tensor, uniform (3×3) or at every quadrature point (3×3×q×c).

    Returns
    -------
    (ndarray, ndarray, ndarray)
        G, its inverse and its determinant (a scalar array, or q×c).

    Raises
    ------
    ValueError
        For a wrong shape, a non-finite entry, a diagonal G with an entry <= 0, or det G <= 0.
    """
    try:
        raw = np.asarray(growth)
        if np.iscomplexobj(raw):
            raise ValueError("growth must be a real tensor, got complex entries")
        G = np.asarray(raw, dtype=float)
    except (TypeError, ValueError) as error:
        if "complex" in str(error):
            raise
        raise ValueError(f"growth must be a finite 3×3 tensor of numbers, got {growth!r}") from error
    if G.shape[:2] != (3, 3) or G.ndim not in (2, 4):
        raise ValueError(f"growth must be a finite 3×3 tensor (or 3×3×points×cells), got shape {G.shape}")
    if not np.all(np.isfinite(G)):
        raise ValueError("growth must be a finite 3×3 tensor, got a non-finite entry")
    diagonal = np.einsum("ii...->i...", G)
    if np.allclose(G, np.einsum("i...,ij->ij...", diagonal, np.eye(3))) and np.any(diagonal <= 0):
        raise ValueError(f"growth must have positive entries on its diagonal, got {diagonal.min()!r}")
    if np.max(np.abs(G)) > 1e6:
        raise ValueError("growth must have entries below 1e6 in size (floating point)")
    moved = np.moveaxis(G, (0, 1), (-2, -1))
    J_G = np.linalg.det(moved)
    if not np.all(J_G > 0):
        raise ValueError(f"growth must have det G > 0, got {float(np.min(J_G))!r}")
    if np.min(J_G) < 1e-12:
        raise ValueError(f"growth must have det G above 1e-12 (floating point), got {float(np.min(J_G))!r}")
    inverse = np.moveaxis(np.linalg.inv(moved), (-2, -1), (0, 1))
    return G, inverse, J_G


def grow(elastic: Any, growth: Any) -> Any:
    """Any felupe material W(A) as a growth material: P = J_G ∂W/∂A G⁻ᵀ at A = F G⁻¹ (1.35, 1.48).

    Parameters
    ----------
    elastic : felupe material
        The elastic part, with ``gradient([A, state])`` and ``hessian([A, state])``.
    growth : array
        G, uniform (3×3) or at every quadrature point (3×3×q×c); see :func:`growth_tensor`.

    Returns
    -------
    felupe.Material
        Evaluated on all cells at once (a per-point G is not split into chunks).
    """
    fem = felupe()
    if not (callable(getattr(elastic, "gradient", None)) and callable(getattr(elastic, "hessian", None))):
        raise ValueError(f"elastic must be a felupe material (with gradient and hessian), got {elastic!r}")
    _, inverse, J_G = growth_tensor(growth)

    def stress(x: list[Any], **_: Any) -> list[Any]:
        F, state = x[0], x[-1]
        A = np.einsum("iJ...,JK...->iK...", F, inverse)
        dWdA = elastic.gradient([A, state])[0]
        return [J_G * np.einsum("iK...,JK...->iJ...", dWdA, inverse), state]

    def elasticity(x: list[Any], **_: Any) -> list[Any]:
        F, state = x[0], x[-1]
        A = np.einsum("iJ...,JK...->iK...", F, inverse)
        tangent = elastic.hessian([A, state])[0]
        return [J_G * np.einsum("iMkN...,JM...,LN...->iJkL...", tangent, inverse, inverse)]

    material = fem.Material(stress, elasticity)
    material.chunksize = None
    return material


def growth_material(mu: float, bulk: float, growth: Sequence[Sequence[float]] | np.ndarray) -> Any:
    """A felupe material for growth: neo-Hookean W at A = F G⁻¹, P = J_G ∂W/∂A G⁻ᵀ (1.35, 1.48).

    Parameters
    ----------
    mu : float
        Shear modulus, > 0.
    bulk : float
        Bulk modulus K, at least 100 µ (nearly incompressible).
    growth : array
        The growth tensor G (3×3, or 3×3×q×c), det G > 0.

    Returns
    -------
    felupe.Material
    """
    fem = felupe()
    mu_ = _positive("mu", mu)
    bulk_ = _bulk(mu_, bulk)
    growth_tensor(growth)
    return grow(fem.NeoHooke(mu=mu_, bulk=bulk_), growth)


def growth_mixed(mu: Any, bulk: float, growth: Any) -> Any:
    """The growth material in a mixed (u, p, J̄) form for felupe's ``FieldsMixed`` (1.35, 1.48).

    The energy is J_G [W_iso(A) + K/2 (J̄/J_G − 1)²] + p (det F − J̄), with the isochoric
    neo-Hookean W_iso = µ/2 (Ī1 − 3), so that the constraint det A = 1 of the chapter is reached as
    K → ∞ without locking (the pressure and J̄ are constant in each cell).

    Parameters
    ----------
    mu : float or array
        Shear modulus, > 0 (an array of shape 1×cells for a modulus per cell).
    bulk : float
        Bulk modulus K, at least 100 µ.
    growth : array
        G, 3×3 or 3×3×q×c.

    Returns
    -------
    felupe.NearlyIncompressible
    """
    fem = felupe()
    try:
        moduli = np.asarray(mu, dtype=float)
    except (TypeError, ValueError) as error:
        raise ValueError(f"mu must be positive numbers (a scalar or 1×cells), got {mu!r}") from error
    if moduli.ndim not in (0, 2) or (moduli.ndim == 2 and moduli.shape[0] != 1):
        raise ValueError(f"mu must be a scalar or an array of shape 1×cells, got shape {moduli.shape}")
    if moduli.size == 0 or not np.all(np.isfinite(moduli)) or np.any(moduli <= 0):
        raise ValueError(f"mu must be positive numbers, got {mu!r}")
    bulk_ = _bulk(float(np.max(moduli)), bulk)
    _, _, J_G = growth_tensor(growth)
    cellwise = J_G.mean(axis=0, keepdims=True) if np.ndim(J_G) == 2 else J_G
    elastic = fem.NeoHooke(mu=moduli if moduli.ndim else float(moduli))
    elastic.chunksize = None
    material = fem.NearlyIncompressible(
        grow(elastic, growth),
        bulk_,
        dUdJ=lambda J, K: K * (J / cellwise - 1),
        d2UdJdJ=lambda J, K: K / cellwise,
    )
    material.chunksize = None
    return material


# ---------------------------------------------------------------------- any W, by tensortrax
_TENSORTRAX = ("exp", "log", "sqrt")  # the functions of a W that tensortrax differentiates


def shear_modulus(W: sp.Expr) -> float:
    """µ = 2 (W₁ + W₂) at the reference state, the small-strain shear modulus of W(I1, I2)."""
    from ..symbols import I1, I2

    value = 2 * (sp.diff(W, I1) + sp.diff(W, I2)).subs({I1: 3, I2: 3})
    try:
        return float(value)
    except TypeError:  # complex, infinite or undefined at the reference state (log(I1 - 3), say)
        raise ValueError(
            f"W must have a finite real shear modulus 2 (W1 + W2) at I1 = I2 = 3 (the reference "
            f"state), got {value}"
        ) from None


def energy_material(W: sp.Expr, bulk: float) -> Any:
    """A nearly incompressible felupe material from a strain energy W(I1, I2) (1.48, 1.49).

    W is evaluated at the isochoric invariants Ī1 = J^(−2/3) I1, Ī2 = J^(−4/3) I2 and augmented by
    K/2 (J − 1)²; felupe differentiates it twice with tensortrax (exact, not finite differences).

    Parameters
    ----------
    W : sympy.Expr
        A strain energy of :mod:`morphosym.constitutive` with numeric constants, e.g.
        ``mooney_rivlin(0.4, 0.1)``.
    bulk : float
        Bulk modulus K, at least 100 times W's shear modulus 2 (W₁ + W₂) at I1 = I2 = 3.

    Returns
    -------
    felupe.Hyperelastic
    """
    fem = felupe()
    from ..symbols import I1, I2
    from ..theory.constitutive import numeric_uniaxial

    numeric_uniaxial(W)  # validates W: a strain energy in I1, I2 with numeric constants
    unsupported = sorted({type(f).__name__ for f in W.atoms(sp.Function)} - set(_TENSORTRAX))
    if unsupported:
        raise ValueError(
            f"W may use only {', '.join(_TENSORTRAX)} in an FE material (tensortrax differentiates "
            f"these); it uses {', '.join(unsupported)}"
        )
    mu = shear_modulus(W)
    if not (math.isfinite(mu) and mu > 0):
        raise ValueError(f"W must have a positive shear modulus 2 (W1 + W2) at I1 = I2 = 3, got {mu!r}")
    bulk_ = _bulk(mu, bulk)
    try:
        import tensortrax.math as tm
    except ImportError as error:  # pragma: no cover - tensortrax comes with the fe extra
        raise FEMissing('any W needs tensortrax: pip install -e ".[fe]"') from error
    modules = [{name: getattr(tm, name) for name in _TENSORTRAX}, "math"]
    energy: Callable[..., Any] = lambdified((I1, I2), W, modules)

    def density(C: Any) -> Any:
        J = tm.linalg.det(C) ** 0.5
        first = tm.trace(C)
        second = (first**2 - tm.trace(C @ C)) / 2
        # outside W's domain (past a locking stretch) the value is nan, reported by the caller's check
        # of the solution; tensortrax may evaluate this in worker threads, so the state is set here
        with np.errstate(invalid="ignore", divide="ignore"):
            return energy(J ** (-2 / 3) * first, J ** (-4 / 3) * second) + bulk_ / 2 * (J - 1) ** 2

    return fem.Hyperelastic(density)


# -------------------------------------------------------------------- small strain (Hooke)
def small_strain_material(E: float, nu: float, growth: Any) -> Any:
    """Small-strain Hooke with the growth as an eigenstrain, σ = C : (ε − (G − 1)) (1.18).

    The additive small-strain counterpart of A = F G⁻¹, as codes with a thermal-expansion analogy
    model growth; it agrees with the multiplicative law to first order in the growth.

    Parameters
    ----------
    E : float
        Young's modulus, > 0.
    nu : float
        Poisson's ratio, in (−1, 0.5).
    growth : array
        G (3×3), det G > 0.

    Returns
    -------
    felupe.Material
    """
    fem = felupe()
    E_ = _positive("E", E)
    try:
        nu_ = float(nu)
    except (TypeError, ValueError) as error:
        raise ValueError(f"nu must be a number in (-1, 0.5), got {nu!r}") from error
    if not -1 < nu_ < 0.5:
        raise ValueError(f"nu must be a number in (-1, 0.5), got {nu!r}")
    G, _, _ = growth_tensor(growth)
    if G.ndim != 2:
        raise ValueError("growth must be a uniform 3×3 tensor for the small-strain material")
    eigen = G - np.eye(3)
    elastic = fem.LinearElastic(E=E_, nu=nu_)

    def stress(x: list[Any], **_: Any) -> list[Any]:
        F, state = x[0], x[-1]
        # felupe's strain is sym(F − 1): shifting F by the eigenstrain gives ε − (G − 1)
        return [elastic.gradient([F - eigen.reshape(3, 3, 1, 1), state])[0], state]

    def elasticity(x: list[Any], **_: Any) -> list[Any]:
        return [elastic.hessian(x)[0]]

    return fem.Material(stress, elasticity)


def energy_values(W: sp.Expr) -> Callable[[np.ndarray], np.ndarray]:
    """W(Ī1, Ī2) evaluated at deformation gradients F (3×3×…), in numpy: for checking that a
    solution stays inside W's domain (a Gent or log energy is finite only below its locking limit)."""
    from ..symbols import I1, I2

    energy = lambdified((I1, I2), W, "numpy")

    def values(F: np.ndarray) -> np.ndarray:
        C = np.einsum("kI...,kJ...->IJ...", F, F)
        J = np.sqrt(np.linalg.det(np.moveaxis(C, (0, 1), (-2, -1))))
        first = np.einsum("ii...->...", C)
        second = (first**2 - np.einsum("ij...,ji...->...", C, C)) / 2
        with np.errstate(all="ignore"):
            return np.asarray(energy(J ** (-2 / 3) * first, J ** (-4 / 3) * second), dtype=complex)

    return values
