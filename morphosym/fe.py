"""Reference solutions for finite-element growth codes, proven on a real FE engine, felupe (1.18, 1.19,
1.50a).

Growth enters felupe as a user material: the elastic energy is evaluated at A = F G⁻¹, so that
P = J_G ∂W/∂A G⁻ᵀ and the consistent tangent ∂P/∂F = J_G (∂²W/∂A∂A)(G⁻ᵀ, G⁻ᵀ), with felupe's nearly
incompressible neo-Hookean W (shear modulus µ, bulk modulus K ≫ µ). Each benchmark builds a mesh,
the growth material, boundary conditions and growth stepping, solves with felupe's Newton solver,
and compares one quantity with the registry's closed form; its error is measured against the bulk
modulus (the incompressible limit is approached as 1/K), so that the convergence order is observed,
not assumed. Install with ``pip install -e ".[fe]"``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._derivation import chapter
from ._numeric import positive_number as _positive

__all__ = ["BENCHMARKS", "Benchmark", "FEMissing", "growth_material", "run_benchmark"]


class FEMissing(ImportError):
    """felupe is not installed: ``pip install -e ".[fe]"``."""


def _felupe() -> Any:
    try:
        import felupe
    except ImportError as error:  # pragma: no cover - exercised where felupe is absent
        raise FEMissing('the FE benchmarks need felupe: pip install -e ".[fe]"') from error
    return felupe




def growth_material(mu: float, bulk: float, growth: Sequence[Sequence[float]] | np.ndarray) -> Any:
    """A felupe material for growth: neo-Hookean W at A = F G⁻¹, P = J_G ∂W/∂A G⁻ᵀ (1.35, 1.48).

    Parameters
    ----------
    mu : float
        Shear modulus, > 0.
    bulk : float
        Bulk modulus K, at least 100 µ (nearly incompressible).
    growth : 3×3 array
        The growth tensor G (uniform), invertible with det G > 0.

    Returns
    -------
    felupe.Material
    """
    fem = _felupe()
    mu_ = _positive("mu", mu)
    bulk_ = _positive("bulk", bulk)
    if bulk_ < 100 * mu_:
        raise ValueError(
            f"bulk must be at least 100 mu (nearly incompressible), got bulk={bulk!r}, mu={mu!r}"
        )
    G = np.asarray(growth, dtype=float)
    if G.shape != (3, 3) or not np.all(np.isfinite(G)):
        raise ValueError(f"growth must be a finite 3×3 tensor, got shape {G.shape}")
    if np.allclose(G, np.diag(np.diag(G))) and np.any(np.diag(G) <= 0):
        raise ValueError(f"growth must have positive entries on its diagonal, got {np.diag(G).tolist()}")
    J_G = float(np.linalg.det(G))
    if not J_G > 0:
        raise ValueError(f"growth must have det G > 0, got {J_G!r}")
    inverse = np.linalg.inv(G)
    elastic = fem.NeoHooke(mu=mu_, bulk=bulk_)

    def stress(x: list[Any], **_: Any) -> list[Any]:
        F, state = x[0], x[-1]
        A = np.einsum("iJ...,JK->iK...", F, inverse)
        return [J_G * np.einsum("iK...,JK->iJ...", elastic.gradient([A, state])[0], inverse), state]

    def elasticity(x: list[Any], **_: Any) -> list[Any]:
        F, state = x[0], x[-1]
        A = np.einsum("iJ...,JK->iK...", F, inverse)
        tangent = elastic.hessian([A, state])[0]
        return [J_G * np.einsum("iMkN...,JM,LN->iJkL...", tangent, inverse, inverse)]

    return fem.Material(stress, elasticity)


@dataclass(frozen=True)
class Benchmark:
    """One FE benchmark's outcome: the FE value, the closed form, and the error against K."""

    name: str
    label: str
    quantity: str
    fe: float
    closed: float
    error: float
    study: tuple[tuple[float, float], ...]  # (bulk modulus, error)
    order: float  # observed order of the error in 1/K

    def row(self) -> tuple[str, ...]:
        """The benchmark as a table row."""
        return (
            self.name,
            f"({self.label})",
            self.quantity,
            f"{self.fe:.10g}",
            f"{self.closed:.10g}",
            f"{self.error:.1e}",
            "exact (rounding)" if math.isnan(self.order) else f"{self.order:.2f} in 1/K",
        )


def _block(fem: Any, cells: Sequence[int]) -> tuple[Any, Any, dict[str, Any]]:
    """A 2 × 0.5 × 0.5 block of hexahedra between walls at x = 0 and x = 2, symmetric in y and z."""
    for n in cells:
        if int(n) != n or n < 2:
            raise ValueError(f"cells must be integers >= 2 per direction (a non-empty mesh), got {cells!r}")
    mesh = fem.Cube(b=(2.0, 0.5, 0.5), n=tuple(int(n) for n in cells))
    field = fem.FieldContainer([fem.Field(fem.RegionHexahedron(mesh), dim=3)])
    bounds = {
        "left": fem.Boundary(field[0], fx=0.0, skip=(0, 1, 1)),
        "right": fem.Boundary(field[0], fx=2.0, skip=(0, 1, 1)),
        "y": fem.Boundary(field[0], fy=0.0, skip=(1, 0, 1)),
        "z": fem.Boundary(field[0], fz=0.0, skip=(1, 1, 0)),
    }
    return mesh, field, bounds


def _solve(fem: Any, solid: Any, bounds: dict[str, Any], bulk: float) -> None:
    # Newton's residual cannot fall below rounding in the bulk term, about K·1e-16
    tolerance = max(1e-10, 1e-12 * bulk)
    fem.Job(steps=[fem.Step(items=[solid], boundaries=bounds)]).evaluate(tol=tolerance, verbose=0)


def _walls_stress(g: float, mu: float, bulk: float, cells: Sequence[int] = (5, 3, 3)) -> float:
    """σ_xx of the block grown by G = diag(g, 1, 1) between the walls, growth stepped in 5 increments."""
    fem = _felupe()
    _, field, bounds = _block(fem, cells)
    solid = fem.SolidBody(growth_material(mu, bulk, np.eye(3)), field)
    for step in np.linspace(1.0, g, 6)[1:]:
        solid.umat = growth_material(mu, bulk, np.diag([step, 1.0, 1.0]))
        _solve(fem, solid, bounds, bulk)
    return float(np.mean(solid.evaluate.cauchy_stress(field)[0, 0]))


def _free_stress(g: float, mu: float, bulk: float) -> float:
    """max |σ| of a block grown uniformly, G = g 1, with only rigid motions suppressed."""
    fem = _felupe()
    mesh = fem.Cube(b=(2.0, 0.5, 0.5), n=(4, 3, 3))
    field = fem.FieldContainer([fem.Field(fem.RegionHexahedron(mesh), dim=3)])
    bounds = {
        "x": fem.Boundary(field[0], fx=0.0, skip=(0, 1, 1)),
        "y": fem.Boundary(field[0], fy=0.0, skip=(1, 0, 1)),
        "z": fem.Boundary(field[0], fz=0.0, skip=(1, 1, 0)),
    }
    solid = fem.SolidBody(growth_material(mu, bulk, np.eye(3)), field)
    for step in np.linspace(1.0, g, 11)[1:]:
        solid.umat = growth_material(mu, bulk, step * np.eye(3))
        _solve(fem, solid, bounds, bulk)
    return float(np.max(np.abs(solid.evaluate.cauchy_stress(field))))


def _homeostasis(target: float, mu: float, bulk: float, k: float = 1.0) -> float:
    """The Cauchy growth law ġ = k(σ − t*) g at the quadrature points, staggered with equilibrium,
    between the walls (λ = 1), to its steady state: the final growth g∞ (1.50a)."""
    fem = _felupe()
    _, field, bounds = _block(fem, (3, 2, 2))
    growth = np.ones(1)
    solid = fem.SolidBody(growth_material(mu, bulk, np.eye(3)), field)
    dt = 0.2 / (k * mu)
    for _ in range(400):
        solid.umat = growth_material(mu, bulk, np.diag([float(growth[0]), 1.0, 1.0]))
        _solve(fem, solid, bounds, bulk)
        sigma = float(np.mean(solid.evaluate.cauchy_stress(field)[0, 0]))
        rate = k * (sigma - target)
        growth = growth * math.exp(rate * dt)  # exact over the step for frozen stress
        if abs(rate) < 1e-13:
            break
    return float(growth[0])


def _study(
    run: Callable[[float], float], closed: float, absolute: bool = False
) -> tuple[float, tuple, float]:
    bulks = (1e3, 1e4, 1e5, 1e6)
    errors = []
    for bulk in bulks:
        value = run(bulk)
        errors.append(abs(value - closed) if absolute else abs(value / closed - 1))
    usable = [(b, e) for b, e in zip(bulks, errors, strict=True) if e > 1e-13]
    if max(errors) < 1e-8:  # exact to rounding at every K: no order to observe
        order = float("nan")
    elif len(usable) >= 2:
        (b0, e0), (b1, e1) = usable[0], usable[-1]
        order = math.log(e0 / e1) / math.log(b1 / b0)
    else:
        order = float("nan")
    return float(value), tuple(zip(bulks, errors, strict=True)), order


def run_benchmark(name: str) -> Benchmark:
    """Run one FE benchmark and compare it with the registry's closed form (1.18, 1.19, 1.50a).

    Parameters
    ----------
    name : str
        A key of :data:`BENCHMARKS`.

    Returns
    -------
    Benchmark
    """
    if name not in BENCHMARKS:
        raise ValueError(f"unknown FE benchmark {name!r}; choose one of {', '.join(BENCHMARKS)}")
    return BENCHMARKS[name]()


def _free() -> Benchmark:
    value, study, order = _study(lambda bulk: _free_stress(1.3, 1.0, bulk), 0.0, absolute=True)
    return Benchmark("free-growth", "1.35", "max |σ|/µ, G = 1.3·1", value, 0.0, study[-1][1], study, order)


def _walls_neo() -> Benchmark:
    closed = float(chapter["1.19"].twin(t=0.5, mu=1.0))
    value, study, order = _study(lambda bulk: _walls_stress(1.5, 1.0, bulk), closed)
    return Benchmark(
        "walls-neo-hookean", "1.19", "σ between walls, g = 1.5", value, closed, study[-1][1], study, order
    )


def _homeostasis_benchmark() -> Benchmark:
    closed = float(chapter["1.50a"].twin(**{"lambda": 1.0}, sigma_star=-0.3, mu=1.0))
    # the chapter's §1.2 law σ = µ(α² − 1/α) is felupe's neo-Hookean with µ_felupe = µ (W = µ/2 (I1 − 3))
    value, study, order = _study(lambda bulk: _homeostasis(-0.3, 1.0, bulk), closed)
    return Benchmark(
        "homeostasis", "1.50a", "g∞, t* = −0.3µ, λ = 1", value, closed, study[-1][1], study, order
    )


#: the FE benchmarks by name
BENCHMARKS: dict[str, Callable[[], Benchmark]] = {
    "free-growth": _free,
    "walls-neo-hookean": _walls_neo,
    "homeostasis": _homeostasis_benchmark,
}
