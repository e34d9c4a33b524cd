"""The onset of mucosal folding on felupe: the grown ring's tangent stiffness loses its definiteness
(§1.4.4), against :func:`morphosym.tube.folding`.

The quarter ring A <= R <= B (the interface at H on element edges) in plane strain, its inner layer
grown by G = diag(γ_r, γ_θ, 1) along the folding path, in the mixed (u, p, J̄) form of the FE
benchmarks; the straight edges are lines of symmetry, so that the ring holds every mode with an even
number of folds n. The outer face is free or held (both components). The base state is followed in
growth by Newton's method; at each growth the tangent matrix of the active degrees of freedom is
factorised (SuperLU) and the sign of its determinant read off: a saddle matrix (the pressures) whose
number of negative eigenvalues grows by one where a mode becomes unstable. The first sign change,
refined by bisection, is the FE g_cr; the eigenvector of the tangent's eigenvalue nearest zero there,
its radial displacement on the inner face expanded in cos nΘ, gives the mode.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._block import solve
from ._engine import count, felupe, growth_mixed
from ._tube import _mesh

__all__ = ["FoldedRing", "FoldingOnset", "folded_ring", "folding_onset"]


@dataclass(frozen=True)
class FoldingOnset:
    """The FE onset of folding.

    Attributes
    ----------
    growth : float
        g at which the tangent first loses its definiteness (bisection to ``tolerance``).
    mode : int
        The even number of folds whose cos nΘ carries most of the critical eigenvector's radial
        displacement on the inner face.
    spectrum : dict
        n → the share of that displacement's energy in cos nΘ (even n up to 40).
    size : float
        The element size h: the longest cell edge in the reference ring.
    """

    growth: float
    mode: int
    spectrum: dict[int, float]
    size: float


def _condensed(matrix: Any, dof1: np.ndarray, displacements: int, cells: int) -> Any:
    """The tangent of the active displacements, the cells' pressures and volume ratios condensed out
    (each cell's (p, J̄) block is 2×2 and couples to no other cell's): K_uu − K_ua K_aa⁻¹ K_au."""
    from scipy import sparse

    active = matrix[dof1][:, dof1].tocsr()
    u = np.flatnonzero(dof1 < displacements)
    a = np.flatnonzero(dof1 >= displacements)
    k_aa = active[a][:, a].tocsr()
    # each cell's block: rows p_c, J̄_c (in that order along ``a``: the pressures, then the volumes)
    p_index, j_index = np.arange(cells), cells + np.arange(cells)
    entry = lambda i, j: np.asarray(k_aa[i, j]).ravel()  # noqa: E731
    pp, pj, jp, jj = (
        entry(p_index, p_index),
        entry(p_index, j_index),
        entry(j_index, p_index),
        entry(j_index, j_index),
    )
    blocks = sparse.csr_matrix(
        (
            np.concatenate([pp, pj, jp, jj]),
            (
                np.concatenate([p_index, p_index, j_index, j_index]),
                np.concatenate([p_index, j_index, p_index, j_index]),
            ),
        ),
        shape=k_aa.shape,
    )
    if abs(k_aa - blocks).max() > 1e-12 * abs(k_aa).max():
        raise RuntimeError("the pressure and volume unknowns couple across cells: no cell-wise condensation")
    det = pp * jj - pj * jp
    inverse = sparse.csr_matrix(
        (
            np.concatenate([jj, -pj, -jp, pp]) / np.concatenate([det] * 4),
            (
                np.concatenate([p_index, p_index, j_index, j_index]),
                np.concatenate([p_index, j_index, p_index, j_index]),
            ),
        ),
        shape=k_aa.shape,
    )
    k_ua, k_au = active[u][:, a], active[a][:, u]
    condensed = active[u][:, u] - k_ua @ inverse @ k_au
    return 0.5 * (condensed + condensed.T)


def _lowest(matrix: Any, count_: int = 3) -> tuple[float, np.ndarray]:
    """The smallest eigenvalue of a symmetric sparse matrix (shift-invert about 0), with its vector."""
    from scipy.sparse.linalg import eigsh

    values, vectors = eigsh(matrix.tocsc(), k=count_, sigma=0.0, which="LM")
    index = int(np.argmin(values))
    return float(values[index]), vectors[:, index]


@dataclass
class _Ring:
    """The grown quarter ring on felupe: its mesh, fields, boundaries and growth, solved by continuation."""

    fem: Any
    A: float
    H: float
    B: float
    mesh: Any
    field: Any
    solid: Any
    bounds: dict[str, Any]
    dof1: np.ndarray
    mu: Any
    ratio: float
    scale: float
    tensor: Any
    step: float
    context: str
    states: dict[float, list[np.ndarray]]

    def grow(self, g: float) -> None:
        """The state at growth g, by Newton in steps from the nearest state solved."""
        nearest = min(self.states, key=lambda known: abs(known - g))
        for f, values in zip(self.field.fields, self.states[nearest], strict=True):
            f.values[:] = values
        steps = max(1, math.ceil(abs(g - nearest) / self.step))
        for fraction in np.linspace(nearest, g, steps + 1)[1:]:
            self.solid.umat = growth_mixed(self.mu, self.ratio, self.tensor(float(fraction)))
            solve(self.fem, [self.solid], self.bounds, self.ratio, self.context)
        self.states[g] = [f.values.copy() for f in self.field.fields]


def _ring(
    A: float,
    H: float,
    B: float,
    growth: str,
    mu_inner: float,
    mu_outer: float,
    outer_face: str,
    radial: int,
    angular: int,
    bulk: float,
    step: float,
    imperfection: tuple[int, float] | None = None,
) -> _Ring:
    """The quarter ring, its inner layer grown by g along the folding path; with ``imperfection``
    (n, ε), the inner layer's growth factors carry the factor 1 + ε (g − 1) cos nΘ."""
    fem = felupe()
    from ..tube.wrinkling import _validated

    A_, H_, B_, *moduli = _validated(A, H, B, growth, outer_face, mu_inner, mu_outer)
    radial, angular = count("radial", radial, 4), count("angular", angular, 8)
    mesh = _mesh(fem, A_, H_, B_, radial, angular, math.pi / 2)
    region = fem.RegionQuad(mesh)
    X = fem.Field(region, dim=2, values=mesh.points).interpolate()
    R = np.hypot(X[0], X[1])
    c, s = X[0] / R, X[1] / R
    centre = np.hypot(*mesh.points[mesh.cells].mean(axis=1).T)
    in_inner = np.broadcast_to(centre < H_, R.shape)
    scale = max(moduli)
    mu = np.where(centre < H_, moduli[0], moduli[1])[None, :] / scale
    ratio = float(bulk) / scale
    growth_mixed(mu * scale, bulk, np.eye(3))  # validates bulk
    points = mesh.points
    radius = np.hypot(points[:, 0], points[:, 1])

    bump = 1.0
    if imperfection is not None:
        folds, size = imperfection
        bump = 1.0 + size * np.cos(folds * np.arctan2(X[1], X[0]))

    def tensor(g: float) -> np.ndarray:
        factor = 1.0 + (bump - 1.0) * (g - 1.0)
        g_r = np.where(in_inner, (g if growth == "isotropic" else 1.0) * factor, 1.0)
        g_t = np.where(in_inner, g * factor, 1.0)
        G = np.zeros((3, 3, *R.shape))
        G[0, 0] = g_r * c * c + g_t * s * s
        G[1, 1] = g_r * s * s + g_t * c * c
        G[0, 1] = G[1, 0] = (g_r - g_t) * c * s
        G[2, 2] = 1.0
        return G

    field = fem.FieldsMixed(region, n=3, planestrain=True)
    bounds = {
        "symmetry": fem.Boundary(
            field[0], mask=np.isclose(points[:, 1], 0.0) & (points[:, 0] > 0), skip=(1, 0)
        ),
        "edge": fem.Boundary(field[0], mask=np.isclose(points[:, 0], 0.0), skip=(0, 1)),
    }
    if outer_face == "fixed":
        bounds["outer"] = fem.Boundary(field[0], mask=np.isclose(radius, B_), skip=(0, 0))
    solid = fem.SolidBody(growth_mixed(mu, ratio, np.eye(3)), field)
    _, dof1 = fem.dof.partition(field, bounds)
    return _Ring(
        fem,
        A_,
        H_,
        B_,
        mesh,
        field,
        solid,
        bounds,
        dof1,
        mu,
        ratio,
        scale,
        tensor,
        step,
        f"folding on felupe (A={A!r}, H={H!r}, B={B!r})",
        {1.0: [f.values.copy() for f in field.fields]},
    )


def folding_onset(
    A: float,
    H: float,
    B: float,
    growth: str = "isotropic",
    mu_inner: float = 1.0,
    mu_outer: float = 1.0,
    outer_face: str = "fixed",
    radial: int = 16,
    angular: int = 48,
    bulk: float = 1e5,
    step: float = 0.02,
    g_max: float = 3.0,
    tolerance: float = 1e-6,
) -> FoldingOnset:
    """The growth at which the grown quarter ring on felupe first admits an even folding mode (§1.4.4).

    Parameters
    ----------
    A, H, B : float
        Reference radii, 0 < A < H < B.
    growth : str
        ``"isotropic"`` (γ_r = γ_θ = g) or ``"hoop"`` (γ_r = 1, γ_θ = g) in the inner layer.
    mu_inner, mu_outer : float
        Neo-Hookean shear moduli, > 0.
    outer_face : str
        ``"free"`` or ``"fixed"`` (both displacement components held).
    radial, angular : int
        Cells across the wall (>= 4) and along the quarter ring (>= 8).
    bulk : float
        Bulk modulus, at least 100 times the larger µ.
    step, g_max : float
        The growth scanned from 1 in steps of ``step`` up to ``g_max``.
    tolerance : float
        The bisection's width in g.

    Returns
    -------
    FoldingOnset
    """
    ring = _ring(A, H, B, growth, mu_inner, mu_outer, outer_face, radial, angular, bulk, step)
    field, mesh, dof1 = ring.field, ring.mesh, ring.dof1
    points = mesh.points
    radius = np.hypot(points[:, 0], points[:, 1])
    A_, B_ = ring.A, ring.B
    displacements, cells = field.fields[0].values.size, mesh.ncells
    u_dofs = dof1[dof1 < displacements]

    def at(g: float) -> tuple[float, np.ndarray]:
        """The lowest eigenvalue of the condensed tangent at growth g, with its eigenvector."""
        ring.grow(g)
        return _lowest(_condensed(ring.solid.assemble.matrix(), dof1, displacements, cells))

    from scipy.optimize import brentq

    previous_g, g = 1.0, 1.0
    while True:
        g = round(g + step, 12)
        if g > g_max:
            raise ValueError(f"no folding onset for growth up to {g_max}")
        if at(g)[0] < 0:
            break
        previous_g = g
    onset = float(brentq(lambda x: at(x)[0], previous_g, g, xtol=tolerance))
    _, vector = at(onset)
    full = np.zeros(displacements)
    full[u_dofs] = vector
    displacement = full.reshape(-1, 2)
    face = np.isclose(radius, A_)
    theta = np.arctan2(points[face, 1], points[face, 0])
    order = np.argsort(theta)
    theta = theta[order]
    u_r = (
        displacement[face, 0] * np.cos(np.arctan2(points[face, 1], points[face, 0]))
        + displacement[face, 1] * np.sin(np.arctan2(points[face, 1], points[face, 0]))
    )[order]
    # the quarter ring's even modes: cos nΘ, n = 0, 2, 4, ..., projected by the trapezoidal rule
    weights = np.gradient(theta)
    spectrum = {}
    for n in range(2, 42, 2):
        basis = np.cos(n * theta)
        spectrum[n] = float(np.sum(weights * u_r * basis) ** 2 / np.sum(weights * basis * basis))
    total = sum(spectrum.values()) or 1.0
    spectrum = {n: value / total for n, value in spectrum.items()}
    radii = np.unique(np.round(radius, 12))
    size = max(float(np.max(np.diff(radii))), B_ * (math.pi / 2) / angular)
    return FoldingOnset(onset, max(spectrum, key=spectrum.get), spectrum, size)


@dataclass(frozen=True)
class FoldedRing:
    """The grown quarter ring past the onset of folding on felupe.

    Attributes
    ----------
    points, cells : numpy.ndarray
        The reference mesh: node coordinates (m×2) and quadrilaterals (c×4).
    displacement : numpy.ndarray
        The displacement of each node (m×2) at the last growth.
    hoop_stress : numpy.ndarray
        The hoop Cauchy stress σ_θθ of each cell (the mean over its quadrature points), in units of
        µ_outer, at the last growth.
    growths : tuple of float
        The growth factors g of the ramp.
    amplitudes : tuple of float
        Half the spread of the inner face's current radius at each g, over the mucosa's thickness H − A.
    mode : int
        The folds imposed by the imperfection: the closed analysis' n_cr among the even modes.
    critical : float
        g_cr of that mode from :func:`morphosym.tube.folding`.
    """

    points: np.ndarray
    cells: np.ndarray
    displacement: np.ndarray
    hoop_stress: np.ndarray
    growths: tuple[float, ...]
    amplitudes: tuple[float, ...]
    mode: int
    critical: float


def folded_ring(
    A: float,
    H: float,
    B: float,
    mu_inner: float = 10.0,
    mu_outer: float = 1.0,
    beyond: float = 1.2,
    imperfection: float = 0.01,
    radial: int = 16,
    angular: int = 144,
    increments: int = 30,
    bulk: float = 1e5,
) -> FoldedRing:
    """The folded mucosa: the grown quarter ring on felupe ramped past g_cr with an imperfection (§1.4.4).

    The ring of :func:`folding_onset` (isotropic growth of the inner layer, outer face held), its inner
    layer's growth factors multiplied by 1 + ε (g − 1) cos nΘ with n the closed analysis' pattern
    among the even modes (those the quarter ring holds), is grown in equal increments of g from 1 to
    ``beyond`` × g_cr(n) by Newton's method from each state. Below g_cr the imperfection's response
    stays small; past it, the folds grow (for a mucosa stiffer than its substrate, a stable wrinkle:
    the ramp goes on; for equal moduli, the path turns back near g_cr and Newton fails, as the
    post-buckling of Biot's instability leads to it).

    Parameters
    ----------
    A, H, B : float
        Reference radii, 0 < A < H < B.
    mu_inner, mu_outer : float
        Neo-Hookean shear moduli, > 0.
    beyond : float
        The last growth over g_cr, in (1, 2].
    imperfection : float
        ε, in (0, 0.1].
    radial, angular : int
        Cells across the wall (>= 4) and along the quarter ring (>= 8).
    increments : int
        Growth increments of the ramp, >= 4.
    bulk : float
        Bulk modulus, at least 100 times the larger µ.

    Returns
    -------
    FoldedRing
    """
    from .._numeric import real_number
    from ..tube import folding

    beyond_ = real_number("beyond", beyond)
    if not 1.0 < beyond_ <= 2.0:
        raise ValueError(f"beyond must be in (1, 2] (the last growth over g_cr), got {beyond!r}")
    size = real_number("imperfection", imperfection)
    if not 0.0 < size <= 0.1:
        raise ValueError(f"imperfection must be in (0, 0.1], got {imperfection!r}")
    steps = count("increments", increments, 4)
    closed = folding(A, H, B, mu_inner=mu_inner, mu_outer=mu_outer, outer_face="fixed", modes=range(2, 61, 2))
    n, critical = closed.mode, closed.growth
    ring = _ring(A, H, B, "isotropic", mu_inner, mu_outer, "fixed", radial, angular, bulk, 0.02, (n, size))
    points = ring.mesh.points
    face = np.isclose(np.hypot(points[:, 0], points[:, 1]), ring.A)
    growths = tuple(float(g) for g in np.linspace(1.0, beyond_ * critical, steps + 1)[1:])
    amplitudes = []
    for g in growths:
        ring.solid.umat = growth_mixed(ring.mu, ring.ratio, ring.tensor(g))
        solve(ring.fem, [ring.solid], ring.bounds, ring.ratio, f"{ring.context} past g_cr at g={g:.6g}")
        current = points[face] + ring.field.fields[0].values[face]
        radius = np.hypot(current[:, 0], current[:, 1])
        amplitudes.append(float((radius.max() - radius.min()) / 2 / (ring.H - ring.A)))
    displacement = ring.field.fields[0].values.copy()
    stress = ring.solid.evaluate.cauchy_stress(ring.field) * ring.scale / mu_outer  # 3×3×q×c
    current = points + displacement
    centre = current[ring.mesh.cells].mean(axis=1)
    angle = np.arctan2(centre[:, 1], centre[:, 0])
    c, s = np.cos(angle), np.sin(angle)
    mean = stress.mean(axis=2)
    hoop = s * s * mean[0, 0] - 2 * s * c * mean[0, 1] + c * c * mean[1, 1]
    return FoldedRing(
        points.copy(), ring.mesh.cells.copy(), displacement, hoop, growths, tuple(amplitudes), n, critical
    )
