"""The generated UMAT as a felupe user material, on the rod benchmarks of ``morphosym fe`` (1.19, 1.50a,
1.50c).

The UMAT (compiled by gfortran, called through ctypes at every quadrature point in one Fortran
loop) gives the Cauchy stress and the Jaumann tangent DDSDDE; felupe needs P and ∂P/∂F, converted
by :func:`~morphosym.export._harness.piola_tangent`. G is felupe's state variable (nine per point,
row-major, as STATEV): felupe keeps the converged values and hands them back at the next step, so
the growth laws run inside the material, implicit in time, with felupe's global Newton on the
UMAT's consistent tangent. Only homogeneous benchmarks are run: in felupe's displacement form a
nearly incompressible body with growth that differs between points locks, so the tube runs the
UMAT's isochoric part (PROPS K = 0) inside felupe's mixed (u, p, J̄) form, as ``fe.growth_mixed``
does with felupe's neo-Hookean.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._harness import Umat, batch, piola_tangent

__all__ = ["UmatRun", "umat_homeostasis", "umat_load_control", "umat_material", "umat_ring", "umat_walls"]


class UmatCutback(ValueError):
    """The UMAT asked for a smaller increment (PNEWDT < 1) somewhere."""


def umat_material(material: Umat, dtime: float, props: np.ndarray | None = None) -> Any:
    """A felupe material calling the UMAT, with G as its nine state variables (1.35, 1.50).

    Parameters
    ----------
    material : Umat
        The compiled UMAT with its PROPS.
    dtime : float
        DTIME of every call (0 for no growth in the call).
    props : array, optional
        PROPS at every quadrature point (NPROPS×q×c, broadcast), e.g. a modulus per layer; default
        the material's.

    Returns
    -------
    felupe.Material
    """
    from ..fe._engine import felupe

    fem = felupe()
    last: dict[str, Any] = {}

    def evaluate(F: np.ndarray, statevars: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        key = (F.tobytes(), statevars.tobytes())
        if last.get("key") != key:
            G = statevars.reshape(3, 3, *F.shape[2:])
            T, ddsdde, G_new, pnewdt = batch(material, F, G, dtime, props)
            if np.any(pnewdt < 1):
                raise UmatCutback("the UMAT asked for a smaller increment (PNEWDT < 1)")
            P, A = piola_tangent(F, T, ddsdde)
            last.update(key=key, P=P, A=A, state=G_new.reshape(9, *F.shape[2:]))
        return last["P"], last["A"], last["state"]

    # copies: felupe's mixed form adds its pressure terms to the returned arrays in place
    def stress(x: list[Any], **_: Any) -> list[Any]:
        P, _, state = evaluate(x[0], x[-1])
        return [P.copy(), state.copy()]

    def elasticity(x: list[Any], **_: Any) -> list[Any]:
        return [evaluate(x[0], x[-1])[1].copy()]

    return fem.Material(stress, elasticity, nstatevars=9)


@dataclass(frozen=True)
class UmatRun:
    """A benchmark run with the UMAT in felupe: its value and every Newton solve's residual norms."""

    value: float
    norms: tuple[tuple[float, ...], ...]

    @property
    def iterations(self) -> int:
        """The most Newton iterations of any solve."""
        return max(len(n) for n in self.norms)


def _solve(
    fem: Any, field: Any, solid: Any, bounds: dict[str, Any], ratio: float, items: Sequence[Any] = ()
) -> list[float]:
    """felupe's Newton to a tolerance above the rounding of the bulk term (as ``fe``: about 1e-12 K/µ,
    felupe's residual being relative to the forces); the residual norms of its iterations."""
    tolerance = max(1e-10, 1e-12 * ratio)
    dof0, dof1 = fem.dof.partition(field, bounds)
    ext0 = fem.dof.apply(field, bounds, dof0)
    newton = getattr(fem, "newtonraphson", None) or fem.newtonrhapson  # renamed in felupe 10.2
    result = newton(
        field, items=[solid, *items], dof0=dof0, dof1=dof1, ext0=ext0, tol=tolerance, maxiter=20, verbose=0
    )
    if not result.success:
        raise ValueError("felupe's Newton did not converge with the UMAT")
    return [float(x) for x in result.fnorms]


def _block(cells: Sequence[int], walls: bool) -> tuple[Any, Any, Any, dict[str, Any]]:
    from ..fe._block import _block as block
    from ..fe._engine import felupe

    fem = felupe()
    mesh, field, bounds = block(fem, cells, walls=walls)
    return fem, mesh, field, bounds


def _state(G: np.ndarray, field: Any) -> np.ndarray:
    shape = field[0].region.dV.shape
    return np.broadcast_to(G.reshape(9, 1, 1), (9, *shape)).copy()


def umat_walls(
    material: Umat, g: float, ratio: float, cells: Sequence[int] = (3, 2, 2), increments: int = 5
) -> UmatRun:
    """σ_xx of the block grown by G = diag(g, 1, 1) between the walls, G in STATEV (1.19).

    The UMAT of the ``prescribed`` law, its PROPS in units of the shear modulus; G is ramped in
    ``increments`` geometric steps, written into felupe's state variables before each solve; ``ratio``
    is K/µ (it sets the attainable residual).
    """
    fem, _, field, bounds = _block(cells, walls=True)
    solid = fem.SolidBody(umat_material(material, 0.0), field)
    norms = []
    for step in np.exp(np.linspace(0.0, np.log(g), increments + 1)[1:]):
        solid.results.statevars = _state(np.diag([step, 1.0, 1.0]), field)
        norms.append(tuple(_solve(fem, field, solid, bounds, ratio)))
    sigma = float(np.mean(solid.evaluate.cauchy_stress(field)[0, 0]))
    return UmatRun(sigma, tuple(norms))


def umat_homeostasis(
    material: Umat, dtime: float, steps: int, ratio: float, cells: Sequence[int] = (3, 2, 2)
) -> UmatRun:
    """g∞ of the Cauchy law between the walls (λ = 1), growth inside the UMAT (1.50a).

    PROPS = (µ, K, k, t*, 1, 0, 0): K = k e1⊗e1, the material point's law. Backward Euler is
    unconditionally stable, so the steps may be long; g∞ is the steady state of every step size.
    """
    fem, _, field, bounds = _block(cells, walls=True)
    solid = fem.SolidBody(umat_material(material, dtime), field)
    norms = [tuple(_solve(fem, field, solid, bounds, ratio)) for _ in range(steps)]
    G = solid.results.statevars.reshape(3, 3, -1)
    return UmatRun(float(np.mean(G[0, 0])), tuple(norms))


def umat_load_control(
    material: Umat, load: float, time: float, steps: int, ratio: float, cells: Sequence[int] = (3, 2, 2)
) -> UmatRun:
    """L(T)/L(0) of the block under a follower end stress σ, the Cauchy law in the UMAT (1.50c).

    The first solve (DTIME = 0) loads the block; then ``steps`` increments of T/steps grow it.
    """
    from ..fe._block import LENGTH

    fem, mesh, field, bounds = _block(cells, walls=False)
    end = fem.RegionHexahedronBoundary(mesh, only_surface=True, mask=np.isclose(mesh.points[:, 0], LENGTH))
    boundary = fem.FieldContainer([fem.Field(end, dim=3)])
    boundary.link(field)
    pressure = fem.SolidBodyPressure(boundary, pressure=-load)
    tip = np.isclose(mesh.points[:, 0], LENGTH)
    solid = fem.SolidBody(umat_material(material, 0.0), field)
    norms = [tuple(_solve(fem, field, solid, bounds, ratio, [pressure]))]
    start = LENGTH + float(np.mean(field[0].values[tip, 0]))
    solid.umat = umat_material(material, time / steps)
    for _ in range(steps):
        norms.append(tuple(_solve(fem, field, solid, bounds, ratio, [pressure])))
    length = LENGTH + float(np.mean(field[0].values[tip, 0]))
    return UmatRun(length / start, tuple(norms))


def umat_ring(
    material: Umat,
    A: float,
    H: float,
    B: float,
    inner: Sequence[float],
    outer: Sequence[float],
    mu_inner: float,
    mu_outer: float,
    bulk: float,
    radial: int = 8,
    opened: bool = False,
    increments: int = 4,
) -> Any:
    """The grown bilayer ring of ``fe.ring`` (T.2, T.3, T.7) with the UMAT as its isochoric part.

    The UMAT of W = µ/2 (I1 − 3) with PROPS = (µ of the point's layer, 0): K = 0 leaves its
    isochoric part, W(Ī1, Ī2) at A = F G⁻¹, G in STATEV (rotated into the polar frame at every
    point); felupe's mixed (u, p, J̄) form adds J_G K/2 (J̄/J_G − 1)², as ``fe.growth_mixed`` does
    (a Q1 displacement form would lock). Plane strain, in units of the larger modulus.

    Returns
    -------
    (morphosym.fe.RingSolution, tuple)
        The solution, and the residual norms of each increment's Newton iterations.
    """
    from ..fe._engine import felupe
    from ..fe._tube import _bounds, _growth, _ring, _solution

    fem = felupe()
    geometry = _ring(fem, A, H, B, radial, opened)
    X = geometry.X
    scale = max(mu_inner, mu_outer)
    props = np.zeros((2, *X.shape[1:]))
    props[0] = np.where(geometry.in_inner, mu_inner / scale, mu_outer / scale)
    ratio = bulk / scale

    def growth(fraction: float) -> np.ndarray:
        return _growth(geometry, inner, outer, fraction)

    field = fem.FieldsMixed(geometry.region, n=3, planestrain=True)
    bounds = _bounds(fem, field, geometry.mesh.points, A, opened)
    isochoric = umat_material(material, 0.0, props)
    norms: list[tuple[float, ...]] = []
    solid = None
    for fraction in np.linspace(0.0, 1.0, increments + 1)[1:]:
        G = growth(fraction)
        cellwise = np.linalg.det(np.moveaxis(G, (0, 1), (-2, -1))).mean(axis=0, keepdims=True)
        mixed = fem.NearlyIncompressible(
            isochoric,
            ratio,
            dUdJ=lambda J, K, w=cellwise: K * (J / w - 1),
            d2UdJdJ=lambda J, K, w=cellwise: K / w,
        )
        # on all cells at once, as fe.growth_mixed: the per-point PROPS and J_G are not split into
        # felupe's chunks of cells (8192 points: more than 2048 quadrilaterals, the half ring at 32)
        mixed.chunksize = None
        if solid is None:
            solid = fem.SolidBody(mixed, field)
        else:
            solid.umat = mixed
        solid.results.statevars = G.reshape(9, *X.shape[1:]).copy()
        norms.append(tuple(_solve(fem, field, solid, bounds, ratio)))
    assert solid is not None
    sigma = scale * solid.evaluate.cauchy_stress(field)
    solution = _solution(geometry, field, sigma, A, B)
    return solution, tuple(norms)
