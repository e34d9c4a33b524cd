"""The rod benchmarks on a block of hexahedra (1.18, 1.19, 1.35, 1.50a, 1.50c).

A 2 × 0.5 × 0.5 block (the rod) with symmetry planes y = 0 and z = 0 and free lateral faces: between
two walls (u_x = 0 at x = 0 and x = 2), free (rigid motions suppressed), or loaded on its end x = 2 by
a follower pressure (a prescribed Cauchy stress). Growth is stepped in increments from G = 1; the
growth laws are integrated at the quadrature points, staggered with equilibrium.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import sympy as sp

from ._engine import energy_material, felupe, grow, growth_material, growth_mixed, small_strain_material

__all__ = [
    "free_stress",
    "homeostasis",
    "load_control",
    "walls_energy",
    "walls_hooke",
    "walls_stress",
]

LENGTH, WIDTH = 2.0, 0.5


def _cells(cells: Sequence[int]) -> tuple[int, int, int]:
    try:
        values = tuple(int(n) for n in cells)
    except (TypeError, ValueError) as error:
        raise ValueError(f"cells must be three integers >= 2 (a non-empty mesh), got {cells!r}") from error
    if len(values) != 3 or any(v != c or v < 2 for v, c in zip(values, cells, strict=True)):
        raise ValueError(f"cells must be three integers >= 2 per direction (a non-empty mesh), got {cells!r}")
    return values  # type: ignore[return-value]


def size(cells: Sequence[int]) -> float:
    """The element size h of the block's mesh: its longest cell edge."""
    nx, ny, nz = _cells(cells)
    return max(LENGTH / (nx - 1), WIDTH / (ny - 1), WIDTH / (nz - 1))


def _block(
    fem: Any, cells: Sequence[int], walls: bool = True, mixed: bool = False
) -> tuple[Any, Any, dict[str, Any]]:
    """The block (``cells`` points per direction), its field (displacements, or the mixed u, p, J̄)
    and its boundary conditions."""
    mesh = fem.Cube(b=(LENGTH, WIDTH, WIDTH), n=_cells(cells))
    region = fem.RegionHexahedron(mesh)
    field = fem.FieldsMixed(region, n=3) if mixed else fem.FieldContainer([fem.Field(region, dim=3)])
    bounds = {
        "left": fem.Boundary(field[0], fx=0.0, skip=(0, 1, 1)),
        "y": fem.Boundary(field[0], fy=0.0, skip=(1, 0, 1)),
        "z": fem.Boundary(field[0], fz=0.0, skip=(1, 1, 0)),
    }
    if walls:
        bounds["right"] = fem.Boundary(field[0], fx=LENGTH, skip=(0, 1, 1))
    return mesh, field, bounds


def solve(fem: Any, items: Sequence[Any], bounds: dict[str, Any], bulk: float) -> None:
    """Newton to a tolerance above the rounding of the bulk term (about K·1e-16)."""
    tolerance = max(1e-10, 1e-12 * bulk)
    job = fem.Job(steps=[fem.Step(items=list(items), boundaries=bounds)])
    job.evaluate(tol=tolerance, verbose=0)
    if tolerance > 1e-10:  # one more Newton step: the error left at that tolerance, squared
        job.evaluate(tol=tolerance, verbose=0)


def _axial_stress(fem: Any, solid: Any, field: Any) -> float:
    return float(np.mean(solid.evaluate.cauchy_stress(field)[0, 0]))


def _grown_between_walls(
    g: float, material: Callable[[np.ndarray], Any], bulk: float, cells: Sequence[int], increments: int = 5
) -> float:
    fem = felupe()
    _, field, bounds = _block(fem, cells)
    solid = fem.SolidBody(material(np.eye(3)), field)
    for step in np.linspace(1.0, g, increments + 1)[1:]:
        solid.umat = material(np.diag([step, 1.0, 1.0]))
        solve(fem, [solid], bounds, bulk)
    return _axial_stress(fem, solid, field)


def walls_stress(g: float, mu: float, bulk: float, cells: Sequence[int] = (5, 3, 3)) -> float:
    """σ_xx of the neo-Hookean block grown by G = diag(g, 1, 1) between the walls (1.19).

    Parameters
    ----------
    g : float
        Axial growth γ = 1 + t, > 0.
    mu, bulk : float
        Shear and bulk moduli, bulk >= 100 mu.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    float
        The FE Cauchy stress σ_xx, compared with (1.19) at t = g − 1.
    """
    return _grown_between_walls(g, lambda G: growth_material(mu, bulk, G), bulk, cells)


def walls_energy(W: sp.Expr, g: float, bulk: float, cells: Sequence[int] = (5, 3, 3)) -> float:
    """σ_xx of a block of any W(I1, I2) grown between the walls, against ``rod.walls_stress(t, W)``.

    Parameters
    ----------
    W : sympy.Expr
        A strain energy with numeric constants (:mod:`morphosym.constitutive`).
    g : float
        Axial growth γ = 1 + t, > 0.
    bulk : float
        Bulk modulus, at least 100 times W's shear modulus.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    float
        The FE Cauchy stress σ_xx.
    """
    elastic = energy_material(W, bulk)
    return _grown_between_walls(g, lambda G: grow(elastic, G), bulk, cells)


def walls_hooke(t: float, E: float, nu: float = 0.3, cells: Sequence[int] = (3, 2, 2)) -> float:
    """σ_xx of a small-strain Hookean block with growth strain t between the walls (1.18).

    Parameters
    ----------
    t : float
        Growth strain (G = diag(1 + t, 1, 1)), > −1.
    E, nu : float
        Young's modulus (> 0) and Poisson's ratio (in (−1, 0.5)).
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    float
        The FE stress, −E t for this additive model; (1.18) is −E t/(1 + t), the same to first
        order in t.
    """
    fem = felupe()
    _, field, bounds = _block(fem, cells)
    solid = fem.SolidBody(small_strain_material(E, nu, np.diag([1.0 + t, 1.0, 1.0])), field)
    solve(fem, [solid], bounds, 1.0)
    # the small-strain stress itself (felupe's Cauchy stress would push it forward by F)
    return float(np.mean(solid.evaluate.gradient(field)[0][0, 0]))


def free_stress(g: float, mu: float, bulk: float, cells: Sequence[int] = (4, 3, 3)) -> float:
    """max |σ| of a block grown uniformly, G = g 1, with only rigid motions suppressed (1.35).

    Parameters
    ----------
    g : float
        Isotropic growth, > 0.
    mu, bulk : float
        Moduli, bulk >= 100 mu.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    float
        The largest stress component anywhere: 0 for compatible growth.
    """
    fem = felupe()
    _, field, bounds = _block(fem, cells, walls=False)
    solid = fem.SolidBody(growth_material(mu, bulk, np.eye(3)), field)
    for step in np.linspace(1.0, g, 11)[1:]:
        solid.umat = growth_material(mu, bulk, step * np.eye(3))
        solve(fem, [solid], bounds, bulk)
    return float(np.max(np.abs(solid.evaluate.cauchy_stress(field))))


def _growth_field(g: np.ndarray) -> np.ndarray:
    G = np.zeros((3, 3, *g.shape))
    G[0, 0], G[1, 1], G[2, 2] = g, 1.0, 1.0
    return G


def homeostasis(
    target: float, mu: float, bulk: float, k: float = 1.0, cells: Sequence[int] = (3, 2, 2)
) -> float:
    """The Cauchy growth law ġ = k(σ − t*) g at the quadrature points between the walls, staggered
    with equilibrium, to its steady state: the final growth g∞ (1.50a).

    In the mixed (u, p, J̄) form: in a displacement form, growth that differs between quadrature
    points meets the bulk modulus, and the staggered update would need steps of 1/(kK).

    Parameters
    ----------
    target : float
        Homeostatic stress t*.
    mu, bulk : float
        Moduli, bulk >= 100 mu.
    k : float
        Growth rate constant, > 0.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    float
        The mean final growth over the quadrature points.
    """
    fem = felupe()
    _, field, bounds = _block(fem, cells, mixed=True)
    solid = fem.SolidBody(growth_mixed(mu, bulk, np.eye(3)), field)
    growth = np.ones(field[0].region.dV.shape)
    dt = 0.2 / (k * mu)
    for _ in range(400):
        solid.umat = growth_mixed(mu, bulk, _growth_field(growth))
        solve(fem, [solid], bounds, bulk)
        sigma = solid.evaluate.cauchy_stress(field)[0, 0]
        rate = k * (sigma - target)
        growth = growth * np.exp(rate * dt)  # exact over the step for a frozen stress
        if np.max(np.abs(rate)) < 1e-13:
            break
    return float(np.mean(growth))


def load_control(
    load: float,
    target: float,
    mu: float,
    bulk: float,
    k: float = 1.0,
    time: float = 1.0,
    steps: int = 10,
    cells: Sequence[int] = (3, 2, 2),
) -> tuple[float, float]:
    """The Cauchy growth law under a prescribed end stress: the block's length L(T)/L(0) (1.50c).

    The body is in the mixed (u, p, J̄) form, so that growth that differs between quadrature points
    is resisted at the scale of µ, not K (the staggered update is then stable at steps of 1/(kµ)).
    The end x = 2 carries a follower pressure −σ (a Cauchy traction σ per current area); the law
    ġ = k(σ_xx − t*) g is integrated at the quadrature points, staggered with equilibrium, and the
    block's current length is measured from the FE displacements.

    Parameters
    ----------
    load : float
        The prescribed axial Cauchy stress σ.
    target : float
        Homeostatic stress t*.
    mu, bulk : float
        Moduli, bulk >= 100 mu.
    k : float
        Growth rate constant, > 0.
    time : float
        The end time T, in units of 1/(k µ), > 0.
    steps : int
        Growth steps, >= 1.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    (float, float)
        L(T)/L(0), against g(T)/g₀ of (1.50c); and the FE stress σ_xx at T, against σ.
    """
    fem = felupe()
    if not (isinstance(steps, int) and steps >= 1):
        raise ValueError(f"steps must be an integer >= 1, got {steps!r}")
    if not (math.isfinite(time) and time > 0):
        raise ValueError(f"time must be a positive number, got {time!r}")
    mesh, field, bounds = _block(fem, cells, walls=False, mixed=True)
    end = fem.RegionHexahedronBoundary(mesh, only_surface=True, mask=np.isclose(mesh.points[:, 0], LENGTH))
    boundary = fem.FieldContainer([fem.Field(end, dim=3)])
    boundary.link(field)
    pressure = fem.SolidBodyPressure(boundary, pressure=-float(load))
    solid = fem.SolidBody(growth_mixed(mu, bulk, np.eye(3)), field)
    tip = np.isclose(mesh.points[:, 0], LENGTH)
    growth = np.ones(field[0].region.dV.shape)
    dt = time / (k * mu) / steps

    def length() -> float:
        return LENGTH + float(np.mean(field[0].values[tip, 0]))

    solve(fem, [solid, pressure], bounds, bulk)
    start = length()
    for _ in range(steps):
        sigma = solid.evaluate.cauchy_stress(field)[0, 0]
        growth = growth * np.exp(k * (sigma - target) * dt)
        solid.umat = growth_mixed(mu, bulk, _growth_field(growth))
        solve(fem, [solid, pressure], bounds, bulk)
    return length() / start, _axial_stress(fem, solid, field)
