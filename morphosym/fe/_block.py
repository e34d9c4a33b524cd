"""The rod benchmarks on a block of hexahedra (1.18, 1.19, 1.35, 1.50a, 1.50c).

A 2 × 0.5 × 0.5 block (the rod) with free lateral faces: between two walls (u_x = 0 at x = 0 and
x = 2, symmetry planes y = 0 and z = 0), free (only rigid motions suppressed, by the 3-2-1 rule), or
loaded on its end x = 2 by a follower pressure (a prescribed Cauchy stress). Growth is stepped in
increments from G = 1; the growth laws are integrated at the quadrature points, staggered with
equilibrium.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import sympy as sp

from .._numeric import positive_number as _positive
from ._engine import (
    MIN_BULK_RATIO,
    NotConverged,
    count,
    energy_material,
    energy_values,
    felupe,
    grow,
    growth_material,
    growth_mixed,
    growth_tensor,
    real_number,
    shear_modulus,
    small_strain_material,
)

__all__ = [
    "affine_growth",
    "free_growth",
    "free_stress",
    "homeostasis",
    "load_control",
    "walls_energy",
    "walls_hooke",
    "walls_stress",
]

LENGTH, WIDTH = 2.0, 0.5


def _cells(cells: Sequence[int]) -> tuple[int, int, int]:
    if isinstance(cells, (str, bytes)) or not all(
        isinstance(n, (int, np.integer)) and not isinstance(n, bool) for n in cells
    ):
        raise ValueError(f"cells must be three integers >= 2 (a non-empty mesh), got {cells!r}")
    try:
        values = tuple(int(n) for n in cells)
    except (TypeError, ValueError) as error:
        raise ValueError(f"cells must be three integers >= 2 (a non-empty mesh), got {cells!r}") from error
    if len(values) != 3 or any(v != c or v < 2 for v, c in zip(values, cells, strict=True)):
        raise ValueError(f"cells must be three integers >= 2 per direction (a non-empty mesh), got {cells!r}")
    return values  # type: ignore[return-value]


def size(cells: Sequence[int]) -> float:
    """The element size h of the block's mesh (``cells`` points per direction): its longest edge."""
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


def solve(fem: Any, items: Sequence[Any], bounds: dict[str, Any], ratio: float, context: str = "") -> None:
    """Newton to a tolerance above the rounding of the bulk term, then one more step.

    felupe's residual norm is relative to the forces, so the rounding it can reach grows with the
    ratio K/µ (about 1e-16 K/µ), not with K itself: ``ratio`` is K/µ (1 for a compressible material).

    Raises
    ------
    NotConverged
        A ValueError naming ``context`` (the call and its inputs) where felupe's Newton fails.
    """
    tolerance = max(1e-10, 1e-12 * ratio)
    job = fem.Job(steps=[fem.Step(items=list(items), boundaries=bounds)])
    try:
        with np.errstate(all="ignore"):  # a failed iterate (J <= 0) is reported below, not warned
            job.evaluate(tol=tolerance, verbose=0)
            if tolerance > 1e-10:  # one more Newton step: the error left at that tolerance, squared
                job.evaluate(tol=tolerance, verbose=0)
    except ValueError as error:  # felupe's NewtonConvergenceError is a ValueError
        raise NotConverged(
            f"{context or 'the FE problem'}: felupe's Newton solver did not converge ({error}); the "
            "growth or load is too large for its increments, or the state is one the material cannot "
            "reach"
        ) from error


def ramp(run: Callable[[int], Any], increments: int) -> Any:
    """``run(increments)``, and again with twice the increments (up to 64) where Newton fails."""
    while True:
        try:
            return run(increments)
        except NotConverged:
            if increments >= 64:
                raise
            increments *= 2


def _axial_stress(solid: Any, field: Any) -> float:
    return float(np.mean(solid.evaluate.cauchy_stress(field)[0, 0]))


def incompressible_enough(solid: Any, field: Any, bulk: float, context: str) -> None:
    """A ValueError where the stress reaches K/100: the body is then far from incompressible, and
    the FE value no longer approximates the chapter's incompressible closed form."""
    largest = float(np.max(np.abs(solid.evaluate.cauchy_stress(field))))
    if largest > bulk / MIN_BULK_RATIO:
        raise ValueError(
            f"{context}: the stress reaches {largest:.3g}, more than bulk/{MIN_BULK_RATIO:g}: the body is "
            "not nearly incompressible at this growth; raise bulk or take a smaller growth"
        )


def _grown_between_walls(
    g: float, material: Callable[[np.ndarray], Any], ratio: float, cells: Sequence[int], context: str
) -> tuple[float, Any, Any]:
    """σ_xx (in units of µ) of the block grown by diag(g, 1, 1) between the walls; ``ratio`` = K/µ."""
    fem = felupe()

    def run(increments: int) -> tuple[float, Any, Any]:
        _, field, bounds = _block(fem, cells)
        solid = fem.SolidBody(material(np.eye(3)), field)
        for step in np.exp(np.linspace(0.0, np.log(g), increments + 1)[1:]):
            solid.umat = material(np.diag([step, 1.0, 1.0]))
            solve(fem, [solid], bounds, ratio, context)
        incompressible_enough(solid, field, ratio, context)
        return _axial_stress(solid, field), solid, field

    return ramp(run, max(5, int(np.ceil(abs(np.log(g)) / np.log(1.1)))))  # at most 10 % per step


def walls_stress(g: float, mu: float, bulk: float, cells: Sequence[int] = (5, 3, 3)) -> float:
    """σ_xx of the neo-Hookean block grown by G = diag(g, 1, 1) between the walls (1.19).

    Parameters
    ----------
    g : float
        Axial growth γ = 1 + t, > 0.
    mu, bulk : float
        Shear and bulk moduli, 100 mu <= bulk <= 1e8 mu.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    float
        The FE Cauchy stress σ_xx, compared with (1.19) at t = g − 1.
    """
    g_ = _positive("g", g)
    growth_material(mu, bulk, np.eye(3))  # validates mu and bulk before any work
    context = f"walls_stress(g={g!r}, mu={mu!r}, bulk={bulk!r})"
    scale = float(mu)  # solved in units of µ (felupe's residual is scaled by forces of order µ)
    ratio = float(bulk) / scale
    return (
        scale * _grown_between_walls(g_, lambda G: growth_material(1.0, ratio, G), ratio, cells, context)[0]
    )


def walls_energy(W: sp.Expr, g: float, bulk: float, cells: Sequence[int] = (5, 3, 3)) -> float:
    """σ_xx of a block of any W(I1, I2) grown between the walls, against ``rod.walls_stress(t, W)``.

    Parameters
    ----------
    W : sympy.Expr
        A strain energy with numeric constants (:mod:`morphosym.constitutive`).
    g : float
        Axial growth γ = 1 + t, > 0.
    bulk : float
        Bulk modulus, from 100 to 1e8 times W's shear modulus.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    float
        The FE Cauchy stress σ_xx.

    Raises
    ------
    ValueError
        Also where the solution leaves W's domain (W not finite and real there, as past a Gent
        energy's locking stretch): a stationary point of W's formula there is no elastic state.
    """
    g_ = _positive("g", g)
    energy_material(W, bulk)  # validates W and bulk
    context = f"walls_energy(W={W}, g={g!r}, bulk={bulk!r})"
    scale = shear_modulus(W)  # solved in units of W's shear modulus
    ratio = float(bulk) / scale
    elastic = energy_material(sp.nsimplify(1 / scale, rational=False) * W, ratio)
    sigma, _, field = _grown_between_walls(g_, lambda G: grow(elastic, G), ratio, cells, context)
    F = field.extract()[0]
    A = np.einsum("iJ...,JK->iK...", F, np.diag([1 / g_, 1.0, 1.0]))
    values = energy_values(W)(A)
    if not np.all(np.isfinite(values)) or np.max(np.abs(values.imag)) > 0:
        raise ValueError(
            f"{context}: the solution leaves the domain of W (W is not finite and real there, e.g. past "
            "a locking stretch); choose a smaller growth g"
        )
    return scale * sigma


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
    t_ = real_number("t", t)
    if not t_ > -1:
        raise ValueError(f"t must be > -1 (a positive growth stretch 1 + t), got {t!r}")
    small_strain_material(E, nu, np.eye(3))  # validates E and nu
    _, field, bounds = _block(fem, cells)
    solid = fem.SolidBody(small_strain_material(1.0, nu, np.diag([1.0 + t_, 1.0, 1.0])), field)  # units of E
    solve(fem, [solid], bounds, 1.0, f"walls_hooke(t={t!r}, E={E!r}, nu={nu!r})")
    # the small-strain stress itself (felupe's Cauchy stress would push it forward by F)
    return float(E) * float(np.mean(solid.evaluate.gradient(field)[0][0, 0]))


def free_growth(
    growth: Any, mu: float, bulk: float, cells: Sequence[int] = (4, 3, 3)
) -> tuple[float, np.ndarray]:
    """A block grown by a uniform diagonal G, free (symmetry planes only): stress-free, F = G (1.35).

    Parameters
    ----------
    growth : float or 3×3 array
        An isotropic growth g (> 0), or a uniform diagonal growth tensor G with positive entries
        (a G that is not diagonal: see :func:`affine_growth`).
    mu, bulk : float
        Moduli, 100 mu <= bulk <= 1e8 mu.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    (float, ndarray)
        The largest absolute stress component anywhere (0 for compatible growth) and the mean
        deformation gradient F (G, for the stress-free state).
    """
    fem = felupe()
    G = np.eye(3) * _positive("growth", growth) if np.ndim(growth) == 0 else growth_tensor(growth)[0]
    if G.ndim != 2 or not np.allclose(G, np.diag(np.diag(G))):
        raise ValueError(
            "growth must be a number or a uniform diagonal 3×3 tensor; for any G use affine_growth"
        )
    growth_material(mu, bulk, G)
    context = f"free_growth(growth={growth!r}, mu={mu!r}, bulk={bulk!r})"
    scale = float(mu)  # solved in units of µ
    ratio = float(bulk) / scale

    def run(increments: int) -> tuple[float, np.ndarray]:
        _, field, bounds = _block(fem, cells, walls=False)  # symmetry planes only: free to grow
        solid = fem.SolidBody(growth_material(1.0, ratio, np.eye(3)), field)
        for step in np.linspace(0.0, 1.0, increments + 1)[1:]:
            solid.umat = growth_material(1.0, ratio, np.eye(3) + step * (G - np.eye(3)))
            solve(fem, [solid], bounds, ratio, context)
        F = field.extract()[0].mean(axis=(-2, -1))
        return scale * float(np.max(np.abs(solid.evaluate.cauchy_stress(field)))), F

    return ramp(run, 10)


def affine_growth(
    growth: Any, mu: float, bulk: float, cells: Sequence[int] = (5, 3, 3)
) -> tuple[float, float]:
    """The patch test of growth: the boundary moved by u = (G − 1)X, G uniform (1.35).

    The stress-free state F = G (A = 1) meets the boundary, so the FE solution must be F = G at every
    quadrature point, the interior nodes included, with no stress. With a G that is not symmetric
    this tells F = AG from F = AGᵀ. (It cannot test how P is pulled back, since ∂W/∂A = 0 there:
    the tests check P and its tangent against finite differences of J_G W(F G⁻¹).)

    Parameters
    ----------
    growth : 3×3 array
        Any uniform growth tensor with det G > 0.
    mu, bulk : float
        Moduli, 100 mu <= bulk <= 1e8 mu.
    cells : three ints
        Mesh points per direction, each >= 3 (so that there are interior nodes).

    Returns
    -------
    (float, float)
        The largest absolute stress component, and the largest absolute entry of F − G over the
        quadrature points.
    """
    fem = felupe()
    G, _, _ = growth_tensor(growth)
    if G.ndim != 2:
        raise ValueError("growth must be a uniform 3×3 tensor")
    growth_material(mu, bulk, G)
    if min(_cells(cells)) < 3:
        raise ValueError(f"cells must be at least 3 per direction (interior nodes), got {cells!r}")
    mesh = fem.Cube(b=(LENGTH, WIDTH, WIDTH), n=_cells(cells))
    points = mesh.points
    surface = (
        np.isclose(points[:, 0], 0)
        | np.isclose(points[:, 0], LENGTH)
        | np.isclose(points[:, 1], 0)
        | np.isclose(points[:, 1], WIDTH)
        | np.isclose(points[:, 2], 0)
        | np.isclose(points[:, 2], WIDTH)
    )
    context = f"affine_growth(growth={growth!r}, mu={mu!r}, bulk={bulk!r})"
    scale = float(mu)  # solved in units of µ
    ratio = float(bulk) / scale

    def run(increments: int) -> tuple[float, float]:
        field = fem.FieldContainer([fem.Field(fem.RegionHexahedron(mesh), dim=3)])
        boundary = fem.Boundary(field[0], mask=surface)
        solid = fem.SolidBody(growth_material(1.0, ratio, np.eye(3)), field)
        for step in np.linspace(0.0, 1.0, increments + 1)[1:]:
            current = np.eye(3) + step * (G - np.eye(3))
            boundary.update(((points @ (current - np.eye(3)).T).ravel())[boundary.dof])
            solid.umat = growth_material(1.0, ratio, current)
            solve(fem, [solid], {"surface": boundary}, ratio, context)
        F = field.extract()[0]
        mismatch = float(np.max(np.abs(F - G.reshape(3, 3, 1, 1))))
        return scale * float(np.max(np.abs(solid.evaluate.cauchy_stress(field)))), mismatch

    return ramp(run, 10)


def free_stress(growth: Any, mu: float, bulk: float, cells: Sequence[int] = (4, 3, 3)) -> float:
    """The largest absolute stress in a block grown by a uniform G, free (1.35): 0, compatible growth.

    Parameters
    ----------
    growth : float or 3×3 array
        As for :func:`free_growth`.
    mu, bulk : float
        Moduli, 100 mu <= bulk <= 1e8 mu.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    float
    """
    return free_growth(growth, mu, bulk, cells)[0]


def _growth_field(g: np.ndarray) -> np.ndarray:
    G = np.zeros((3, 3, *g.shape))
    G[0, 0], G[1, 1], G[2, 2] = g, 1.0, 1.0
    return G


def _law_inputs(target: Any, mu: Any, bulk: Any, k: Any) -> tuple[float, float, float, float]:
    """The growth law's inputs validated and in units of µ (stresses /µ, rates kµ): t*, µ, K/µ, kµ."""
    target_, mu_, k_ = real_number("target", target), _positive("mu", mu), _positive("k", k)
    growth_mixed(mu_, bulk, np.eye(3))  # validates bulk
    return target_ / mu_, mu_, float(bulk) / mu_, k_ * mu_


def homeostasis(
    target: float, mu: float, bulk: float, k: float = 1.0, cells: Sequence[int] = (3, 2, 2)
) -> float:
    """The Cauchy growth law ġ = k(σ − t*) g at the quadrature points between the walls, staggered
    with equilibrium, to its steady state: the final growth g∞ (1.50a).

    In the mixed (u, p, J̄) form: in a displacement form, growth that differs between quadrature
    points meets the bulk modulus, and the staggered update would need steps of 1/(kK). The step
    is 0.5/(k(3µ + 3 abs(t*))), below the stability limit of the explicit update (the stiffness
    µ(2α² + 1/α) of the law is at most about 3µ + 3 abs(t*) near the steady state); g∞ does not depend
    on k.

    Parameters
    ----------
    target : float
        Homeostatic stress t*.
    mu, bulk : float
        Moduli, 100 mu <= bulk <= 1e8 mu.
    k : float
        Growth rate constant, > 0.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    float
        The mean final growth over the quadrature points.

    Raises
    ------
    NotConverged
        If the growth has not settled (the rate ġ below 1e-13 k µ everywhere) within 4000 steps.
    """
    fem = felupe()
    target_, _, bulk_, k_ = _law_inputs(target, mu, bulk, k)  # units of µ: µ = 1
    mu_ = 1.0
    _, field, bounds = _block(fem, cells, mixed=True)
    solid = fem.SolidBody(growth_mixed(mu_, bulk_, np.eye(3)), field)
    growth = np.ones(field[0].region.dV.shape)
    dt = 0.5 / (k_ * (3 * mu_ + 3 * abs(target_)))
    context = f"homeostasis(target={target!r}, mu={mu!r}, bulk={bulk!r}, k={k!r})"
    for _ in range(4000):
        solid.umat = growth_mixed(mu_, bulk_, _growth_field(growth))
        solve(fem, [solid], bounds, bulk_ / mu_, context)
        sigma = solid.evaluate.cauchy_stress(field)[0, 0]
        rate = k_ * (sigma - target_)
        if np.max(np.abs(rate)) < 1e-13 * k_ * mu_:
            return float(np.mean(growth))
        growth = growth * np.exp(rate * dt)  # exact over the step for a frozen stress
    raise NotConverged(f"{context}: the growth did not settle within 4000 steps")


def load_control(
    load: float,
    target: float,
    mu: float,
    bulk: float,
    k: float = 1.0,
    time: float = 1.0,
    steps: int = 8,
    cells: Sequence[int] = (3, 2, 2),
) -> tuple[float, float]:
    """The Cauchy growth law under a prescribed end stress: the block's length L(T)/L(0) (1.50c).

    The end x = 2 carries a follower pressure −σ (a Cauchy traction σ per current area); the law
    ġ = k(σ_xx − t*) g is integrated at the quadrature points by Heun's method (explicit,
    second order, which knows nothing of the exponential), staggered with equilibrium, and the
    block's current length is measured from the FE displacements. The body is in the mixed
    (u, p, J̄) form, so that growth that differs between points is resisted at the scale of µ.

    Parameters
    ----------
    load : float
        The prescribed axial Cauchy stress σ.
    target : float
        Homeostatic stress t*.
    mu, bulk : float
        Moduli, 100 mu <= bulk <= 1e8 mu.
    k : float
        Growth rate constant, > 0.
    time : float
        The end time T, in units of 1/(k µ), > 0.
    steps : int
        Time steps, >= 1.
    cells : three ints
        Mesh points per direction, each >= 2.

    Returns
    -------
    (float, float)
        L(T)/L(0), against g(T)/g₀ of (1.50c); and the FE stress σ_xx at T, against σ.
    """
    fem = felupe()
    target_, scale, bulk_, k_ = _law_inputs(target, mu, bulk, k)  # units of µ: µ = 1
    load_, mu_ = real_number("load", load) / scale, 1.0
    time_ = _positive("time", time)
    steps_ = count("steps", steps, 1)
    mesh, field, bounds = _block(fem, cells, walls=False, mixed=True)
    end = fem.RegionHexahedronBoundary(mesh, only_surface=True, mask=np.isclose(mesh.points[:, 0], LENGTH))
    boundary = fem.FieldContainer([fem.Field(end, dim=3)])
    boundary.link(field)
    pressure = fem.SolidBodyPressure(boundary, pressure=-load_)
    solid = fem.SolidBody(growth_mixed(mu_, bulk_, np.eye(3)), field)
    tip = np.isclose(mesh.points[:, 0], LENGTH)
    dt = time_ / (k_ * mu_) / steps_
    context = f"load_control(load={load!r}, target={target!r}, mu={mu!r}, bulk={bulk!r}, time={time!r})"

    def rate(growth: np.ndarray) -> np.ndarray:
        """ġ at the quadrature points, from the equilibrium of the body grown by ``growth``."""
        solid.umat = growth_mixed(mu_, bulk_, _growth_field(growth))
        solve(fem, [solid, pressure], bounds, bulk_ / mu_, context)
        return k_ * (solid.evaluate.cauchy_stress(field)[0, 0] - target_) * growth

    growth = np.ones(field[0].region.dV.shape)
    slope = rate(growth)
    start = LENGTH + float(np.mean(field[0].values[tip, 0]))
    for _ in range(steps_):
        predicted = growth + dt * slope
        if np.any(predicted <= 0):
            raise ValueError(f"{context}: the growth would resorb to zero in one step; take more steps")
        growth = growth + dt / 2 * (slope + rate(predicted))
        slope = rate(growth)
    length = LENGTH + float(np.mean(field[0].values[tip, 0]))
    return length / start, scale * _axial_stress(solid, field)
