"""The plane-strain incremental equations of a pre-stressed incompressible tube for a circumferential
mode n, derived with SymPy in Stroh form y' = M(r) y, and two independent solvers of their
bifurcation problem (§1.4.4, the mucosal-folding analysis of :mod:`~morphosym.tube.wrinkling`).

Derivation (done once, symbolically, for any isotropic energy): about a base state with principal
axes (e_r, e_θ, e_z) and pressure p̄(r), the incremental nominal stress of an incompressible solid is
ṡ_pi = A_piqj ∂u_j/∂x_q + p̄ ∂u_p/∂x_i − ṗ δ_pi, with the instantaneous moduli A_piqj of the base
state (in plane strain the six A_rrrr, A_θθθθ, A_rrθθ = A_θθrr, A_rθrθ, A_θrθr, A_rθθr = A_θrrθ, each a
function of r); equilibrium is div ṡ = 0 (first index) and incompressibility div u = 0, in
cylindrical components. The mode u = (U(r) cos nθ, V(r) sin nθ, 0), ṗ = Q(r) cos nθ separates them
into two second-order ODEs and one first-order constraint, which SymPy solves for (U', V'', Q'): the
state y = (U, V, V', Q). The field equations are those of T.8's three-dimensional system
(:mod:`._increments`, written once), without z. The tractions on r = const are ṡ_rr, ṡ_rθ. A
neo-Hookean layer has A_piqj = µ δ_ij B_pq (A_rrrr = A_rθrθ = µ b_r, A_θθθθ = A_θrθr = µ b_θ, the
others zero).

Solvers, sharing nothing but M and the face rows:

- **compound matrix**: the 2-compound φ = y⁽¹⁾ ∧ y⁽²⁾ of the two solutions that leave the bore
  traction-free, integrated by SciPy (φ' = M⁽²⁾ φ, renormalised on the way; the exterior product
  removes the parasitic growth r^{±n} that ruins plain shooting at large n), carried across the
  interface by the compound of the continuity map; the condition is the 2×2 minor of the outer
  face's tractions (free face) or displacements (fixed face).
- **Chebyshev collocation**: y' = M y collocated on each layer, with the face and interface rows in
  place of one row per component and end; the condition is its scaled determinant.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache
from itertools import combinations, pairwise
from typing import Any

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp
from scipy.linalg import block_diag as scipy_block_diag

from .._numeric import lambdified
from . import _increments

__all__ = [
    "MODULI_RANGE",
    "RATES",
    "PlaneLayer",
    "Unresolved",
    "collocation_condition",
    "collocation_determinant",
    "collocation_root",
    "compound_condition",
    "neo_hookean",
    "plane_system",
]

#: the coefficients a layer supplies at each r: the six moduli, p̄, and the derivatives
#: A_rrrr', A_rrθθ', A_rθrθ', A_rθθr', p̄'
Coefficients = Callable[[float], Sequence[float]]

MODULI = ("A_rrrr", "A_tttt", "A_rrtt", "A_rtrt", "A_trtr", "A_rttr")
#: the moduli whose r-derivative the coefficients carry, after p̄
RATES = ("A_rrrr", "A_rrtt", "A_rtrt", "A_rttr")
#: the face conditions: traction-free, or held (zero displacement)
FACES = ("free", "fixed")


def neo_hookean(mu: Any, b_r: Any, b_t: Any, db_r: Any, pbar: Any, dpbar: Any) -> tuple[Any, ...]:
    """The coefficients of a neo-Hookean layer, A_piqj = µ δ_ij B_pq (§1.4.4): A_rrrr = A_rθrθ = µ b_r,
    A_θθθθ = A_θrθr = µ b_θ, the others zero, then p̄ and the derivatives in :data:`Coefficients`' order."""
    return (mu * b_r, mu * b_t, 0.0, mu * b_r, mu * b_t, 0.0, pbar, mu * db_r, 0.0, mu * db_r, 0.0, dpbar)


class Unresolved(ValueError):
    """A base state the solvers cannot resolve in float64: its moduli vary across a layer by more
    than :data:`MODULI_RANGE` (an energy that stiffens exponentially, say), and the collocation
    determinant's sign is noise; the folding analysis then refuses, rather than reports a root."""


#: the largest ratio of a layer's shear modulus A_rθrθ between two of its points that is solved
MODULI_RANGE = 1e12


@dataclass(frozen=True)
class PlaneLayer:
    """A layer of the base state: its current radii [inner, outer] and its coefficients at r."""

    inner: float
    outer: float
    coefficients: Coefficients


@cache
def plane_system() -> tuple[Callable[..., np.ndarray], Callable[..., np.ndarray], dict[str, sp.Expr]]:
    """The plane-strain incremental equations of mode n solved for y' = M y, and the face tractions (§1.4.4).

    Returns
    -------
    (matrix, tractions, equations)
        ``matrix(r, n, *c)`` is M (4×4) and ``tractions(r, n, *c)`` the 2×4 map from y = (U, V, V', Q)
        to (ṡ_rr, ṡ_rθ), for the coefficients c of :data:`Coefficients`; ``equations`` the separated
        equilibrium and incompressibility.
    """
    r = sp.Symbol("r", positive=True)
    n = sp.Symbol("n", positive=True)
    theta = sp.Symbol("theta", real=True)
    U, V, Q = (sp.Function(name)(r) for name in "UVQ")
    a = {name: sp.Function(name)(r) for name in MODULI}
    pb = sp.Function("pbar")(r)
    ur, ut = U * sp.cos(n * theta), V * sp.sin(n * theta)
    pdot = Q * sp.cos(n * theta)
    # the field equations in cylindrical components, as in three dimensions (:mod:`._increments`):
    # no z, so only the six moduli of the plane enter
    z = sp.Symbol("z", real=True)
    grad = _increments.gradient({"r": ur, "t": ut}, r, theta, z)
    plane = (("r", "r"), ("r", "t"), ("t", "r"), ("t", "t"))
    s = _increments.nominal_stress(grad, a, pb, pdot, plane)
    div = _increments.divergence(s, r, theta, z)
    div_r, div_t = div["r"], div["t"]
    incompressible = grad[("r", "r")] + grad[("t", "t")]
    at = {theta: sp.Rational(1, 7) / n}  # a generic angle: the mode's factor divides out
    separated = [
        sp.expand(sp.simplify((e / mode).subs(at)))
        for e, mode in (
            (div_r, sp.cos(n * theta)),
            (div_t, sp.sin(n * theta)),
            (incompressible, sp.cos(n * theta)),
        )
    ]
    y = sp.symbols("U V dV Q")
    c = sp.symbols(" ".join(MODULI) + " pbar dA_rrrr dA_rrtt dA_rtrt dA_rttr dpbar")
    dU, d2U, d2V, dQ = sp.symbols("dU d2U d2V dQ")
    replace = {
        sp.Derivative(U, (r, 2)): d2U,
        sp.Derivative(V, (r, 2)): d2V,
        sp.Derivative(U, r): dU,
        sp.Derivative(V, r): y[2],
        sp.Derivative(Q, r): dQ,
        sp.Derivative(a["A_rrrr"], r): c[7],
        sp.Derivative(a["A_rrtt"], r): c[8],
        sp.Derivative(a["A_rtrt"], r): c[9],
        sp.Derivative(a["A_rttr"], r): c[10],
        sp.Derivative(pb, r): c[11],
    }
    functions = {U: y[0], V: y[1], Q: y[3], pb: c[6], **{a[name]: c[i] for i, name in enumerate(MODULI)}}
    plain = [e.subs(replace).subs(functions) for e in separated]
    leftover = set().union(*(e.atoms(sp.Derivative) for e in plain))
    if leftover:  # a derivative of a modulus the coefficients do not supply
        raise RuntimeError(f"the incremental equations need derivatives not supplied: {leftover}")
    first = sp.solve(plain[2], dU)[0]
    second = sp.diff(first.subs({y[0]: U, y[1]: V}), r)  # U'' from the constraint
    second = second.subs({sp.Derivative(U, r): first, sp.Derivative(V, r): y[2]}).subs({U: y[0], V: y[1]})
    solved = sp.solve([e.subs({dU: first, d2U: second}) for e in plain[:2]], [dQ, d2V], dict=True)[0]
    rates = [first, y[2], solved[d2V], solved[dQ]]
    matrix = sp.Matrix([[sp.diff(rate, v) for v in y] for rate in rates])
    faces = [
        (s[("r", "r")] / sp.cos(n * theta)).subs(at),
        (s[("r", "t")] / sp.sin(n * theta)).subs(at),
    ]
    traction = [sp.expand(sp.simplify(f)).subs(replace).subs(functions).subs(dU, first) for f in faces]
    traction_matrix = sp.Matrix([[sp.diff(t, v) for v in y] for t in traction])
    arguments = (r, n, *c)
    return (
        # nested lists, not arrays: an entry that is a constant stays a number when r is an array
        lambdified(arguments, matrix.tolist(), "numpy"),
        lambdified(arguments, traction_matrix.tolist(), "numpy"),
        {"r": separated[0], "theta": separated[1], "div u": separated[2]},
    )


def _m(r: float, n: float, layer: PlaneLayer) -> np.ndarray:
    return np.asarray(plane_system()[0](r, n, *layer.coefficients(r)), dtype=float)


def _m_at(radii: np.ndarray, n: float, layer: PlaneLayer) -> np.ndarray:
    """M at every radius of ``radii`` at once, shape (len(radii), 4, 4) (coefficients that accept arrays)."""
    return np.moveaxis(_m_entries(radii, n, layer), -1, 0)


def _m_entries(radii: np.ndarray, n: float, layer: PlaneLayer) -> np.ndarray:
    """M at every radius of ``radii``, shape (4, 4, len(radii)): M_ij(r_p) at [i, j, p]."""
    rows = plane_system()[0](radii, n, *layer.coefficients(radii))
    entries = np.empty((4, 4, radii.size))
    for i, row in enumerate(rows):
        for j, value in enumerate(row):
            entries[i, j] = value  # a constant entry (a number) fills its row of radii
    return entries


def _t(r: float, n: float, layer: PlaneLayer) -> np.ndarray:
    return np.asarray(plane_system()[1](r, n, *layer.coefficients(r)), dtype=float)


# ------------------------------------------------------------------------------- compound matrix
_PAIRS = tuple(combinations(range(4), 2))  #: the 2-compound's components φ_ij, i < j


def _compound_tensor() -> np.ndarray:
    """The linear map M ↦ M⁽²⁾ of :func:`_compound` as a 36×16 matrix of 0, ±1."""
    out = np.zeros((6, 6, 4, 4))
    for row, (i, j) in enumerate(_PAIRS):
        for col, (k, m) in enumerate(_PAIRS):
            # d φ_ij = Σ_s M_is φ_sj + M_js φ_is
            if m == j:
                out[row, col, i, k] += 1.0
            if k == j:
                out[row, col, i, m] -= 1.0
            if k == i:
                out[row, col, j, m] += 1.0
            if m == i:
                out[row, col, j, k] -= 1.0
    return out.reshape(36, 16)


_COMPOUND = _compound_tensor()


def _compound(matrix: np.ndarray) -> np.ndarray:
    """The 6×6 map of φ = y ∧ z induced by y' = M y, z' = M z: (M y) ∧ z + y ∧ (M z). Each entry
    is one entry of M or the sum of two (so the product by the constant :data:`_COMPOUND` is exact
    in any order)."""
    return (_COMPOUND @ matrix.reshape(16)).reshape(6, 6)


def _wedge(y: np.ndarray, z: np.ndarray) -> np.ndarray:
    return np.array([y[i] * z[j] - y[j] * z[i] for i, j in _PAIRS])


def _minors(rows: np.ndarray) -> np.ndarray:
    """The linear form φ ↦ det[rows y, rows z] for φ = y ∧ z (rows: 2×4)."""
    return np.array([rows[0, i] * rows[1, j] - rows[0, j] * rows[1, i] for i, j in _PAIRS])


def _compound_map(c: np.ndarray) -> np.ndarray:
    """The 6×6 second compound of a 4×4 map: (C y) ∧ (C z) = C⁽²⁾ (y ∧ z)."""
    return np.array([[c[i, k] * c[j, m] - c[i, m] * c[j, k] for k, m in _PAIRS] for i, j in _PAIRS])


def _across(r: float, n: float, left: PlaneLayer, right: PlaneLayer) -> np.ndarray:
    """The map y_left ↦ y_right at an interface: U, V continuous, the tractions continuous."""
    t_left, t_right = _t(r, n, left), _t(r, n, right)
    c = np.zeros((4, 4))
    c[0, 0] = c[1, 1] = 1.0
    # t_right[:, [0, 1]] (U, V) + t_right[:, [2, 3]] (V', Q) = t_left y
    rest = np.linalg.solve(t_right[:, 2:], t_left - t_right[:, :2] @ np.eye(4)[:2])
    c[2:] = rest
    return c


def compound_condition(layers: Sequence[PlaneLayer], n: float, outer_face: str = "free") -> float:
    """The bifurcation condition by the compound matrix method: the outer face's 2×2 minor of the two
    bore-free solutions (their tractions for a free face, their displacements for a fixed one), the
    compound normalised to unit length (§1.4.4)."""
    first = layers[0]
    bore = _t(first.inner, n, first)
    # the bore-free solutions with (U, V) = (1, 0) and (0, 1): a basis that varies smoothly with the
    # base state (an SVD's null space may flip its orientation between two states, and the
    # condition's sign with it)
    rest = np.linalg.solve(bore[:, 2:], -bore[:, :2])
    phi = _wedge(np.r_[1.0, 0.0, rest[:, 0]], np.r_[0.0, 1.0, rest[:, 1]])
    phi /= np.linalg.norm(phi)
    for index, layer in enumerate(layers):
        if index:
            phi = _compound_map(_across(layer.inner, n, layers[index - 1], layer)) @ phi
            phi /= np.linalg.norm(phi)
        pieces = np.linspace(layer.inner, layer.outer, 9)
        for low, high in pairwise(pieces):
            solution = solve_ivp(
                lambda r, v, layer=layer: _compound(_m(r, n, layer)) @ v,
                (low, high),
                phi,
                method="DOP853",
                rtol=1e-11,
                atol=1e-14,
            )
            phi = solution.y[:, -1]
            phi /= np.linalg.norm(phi)
    last = layers[-1]
    rows = _t(last.outer, n, last) if outer_face == "free" else np.eye(4)[:2]
    form = _minors(rows)
    return float(form @ phi / np.linalg.norm(form))


# ------------------------------------------------------------------------- Chebyshev collocation
def _chebyshev(points: int, a: float, b: float) -> tuple[np.ndarray, np.ndarray]:
    """The Chebyshev points of [a, b] from a to b and their differentiation matrix."""
    x, d = _unit_chebyshev(points)
    return a + (b - a) * (1.0 - x) / 2.0, -2.0 / (b - a) * d


@cache
def _unit_chebyshev(points: int) -> tuple[np.ndarray, np.ndarray]:
    """The Chebyshev points cos(πj/N) of [−1, 1] and their differentiation matrix (Trefethen's cheb)."""
    x = np.cos(np.pi * np.arange(points + 1) / points)
    c = np.hstack([2.0, np.ones(points - 1), 2.0]) * (-1.0) ** np.arange(points + 1)
    dx = x[:, None] - x[None, :]
    d = np.outer(c, 1.0 / c) / (dx + np.eye(points + 1))
    d -= np.diag(d.sum(axis=1))
    x.flags.writeable = d.flags.writeable = False
    return x, d


def collocation_condition(
    layers: Sequence[PlaneLayer], n: float, outer_face: str = "free", points: int = 40
) -> float:
    """The bifurcation condition by Chebyshev collocation of y' = M y on every layer: the scaled
    determinant of the collocation matrix with the faces' and interfaces' rows (§1.4.4), as
    sign · |det|^(1/size) (of order one; for a root, refine with :func:`collocation_root`)."""
    sign, logdet, size = collocation_determinant(layers, n, outer_face, points)
    return float(sign * math.exp(logdet / size))


def collocation_root(
    parts: Callable[[float], tuple[float, float, int]], low: float, high: float, tolerance: float = 1e-13
) -> float:
    """The root in [low, high] of a collocation determinant whose sign changes there (§1.4.4).

    ``parts(x)`` gives :func:`collocation_determinant`'s (sign, log|det|, size) at x. Brent's method
    runs on sign · exp(log|det| − log|det(low)|), which is analytic through the root (where
    |det|^(1/size) has a cusp that reduces Brent's method to bisection), to ``tolerance`` (absolute,
    and relative from 1e-13 on: ten times that)."""
    from scipy.optimize import brentq

    reference = parts(low)[1]

    def smooth(x: float) -> float:
        sign, logdet, _ = parts(x)
        return float(sign * math.exp(min(logdet - reference, 700.0)))

    return float(brentq(smooth, low, high, xtol=tolerance, rtol=max(1e-14, tolerance / 10), maxiter=200))


def collocation_determinant(
    layers: Sequence[PlaneLayer], n: float, outer_face: str = "free", points: int = 40
) -> tuple[float, float, int]:
    """The collocation matrix's determinant (rows scaled to unit length) as (sign, log|det|, size).

    The matrix is block diagonal, a block of 4(points + 1) rows per layer, but for the interface rows
    (continuity of displacement and traction), which reach into the neighbouring layer: it is built
    as its blocks and those rows' entries outside them, and its determinant is the blocks' times a
    small correction (:func:`_block_logdet`)."""
    m = points + 1
    block = 4 * m
    count = len(layers)
    size = block * count
    rows, cols = _placement(m)
    blocks = []
    for layer in layers:
        radii, d1 = _chebyshev(points, layer.inner, layer.outer)
        local = np.zeros((block, block))
        for i in range(4):
            local[i * m : (i + 1) * m, i * m : (i + 1) * m] = d1
        local[rows, cols] -= _m_entries(radii, n, layer)  # −M_ij(r_p)
        blocks.append(local)
    # the interface rows: (layer, row in its block) and their entries outside the block
    coupled: list[tuple[int, int]] = []
    outside = np.zeros((2 * 2 * (count - 1), size))

    def put(layer: int, row: int, point: int, values: np.ndarray) -> None:
        blocks[layer][row] = 0.0
        blocks[layer][row, point::m] += values  # components 0..3 at the point

    first, last = layers[0], layers[-1]
    faces = _t(first.inner, n, first)
    for j in range(2):
        put(0, j * m, 0, faces[j])  # the bore: rows of components 0, 1 at the first point
    faces = _t(last.outer, n, last) if outer_face == "free" else np.eye(4)[:2]
    for j in range(2):
        put(count - 1, (2 + j) * m + points, points, faces[j])
    for index in range(1, count):
        left, right = layers[index - 1], layers[index]
        t_left, t_right = _t(left.outer, n, left), _t(right.inner, n, right)
        for j in range(2):  # displacement continuity in the left layer's rows 2, 3 at its last point
            row = (2 + j) * m + points
            blocks[index - 1][row] = 0.0
            blocks[index - 1][row, j * m + points] = 1.0
            outside[len(coupled), index * block + j * m] = -1.0
            coupled.append((index - 1, row))
        for j in range(2):  # traction continuity in the right layer's rows 0, 1 at its first point
            put(index, j * m, 0, -t_right[j])
            outside[len(coupled), (index - 1) * block + points : index * block : m] += t_left[j]
            coupled.append((index, j * m))
    # each row to unit size (its largest entry, inside or outside its block: no overflow)
    scales = [np.max(np.abs(local), axis=1) for local in blocks]
    for k, (layer, row) in enumerate(coupled):
        scales[layer][row] = max(scales[layer][row], float(np.max(np.abs(outside[k]))))
        outside[k] /= scales[layer][row]
    for local, scale in zip(blocks, scales, strict=True):
        local /= scale[:, None]
    sign, logdet = _block_logdet(blocks, coupled, outside)
    return float(sign), float(logdet), size


@cache
def _placement(m: int) -> tuple[np.ndarray, np.ndarray]:
    """The rows i m + p and columns j m + p of −M_ij(r_p) in a layer's block, for every i, j, p."""
    nodes = np.arange(m)
    components = np.arange(4)
    rows = (components[:, None, None] * m + nodes[None, None, :]).repeat(4, axis=1)
    cols = (components[None, :, None] * m + nodes[None, None, :]).repeat(4, axis=0)
    return rows, cols


def _block_logdet(
    blocks: Sequence[np.ndarray], coupled: Sequence[tuple[int, int]], outside: np.ndarray
) -> tuple[float, float]:
    """sign and log|det| of M = B + P E: B block diagonal (``blocks``), P the unit columns of the
    ``coupled`` rows (layer, row) and E their entries outside their blocks (``outside``, one row
    each, in the whole matrix's columns). det M = det B · det(I + E B⁻¹ P): the blocks' LU
    factorisations cost a fraction of the whole's (a quarter for two layers)."""
    from scipy.linalg.lapack import dgetrf, dgetrs

    block = blocks[0].shape[0]
    solved = np.zeros((block * len(blocks), len(coupled)))  # B⁻¹ P
    sign, logdet = 1.0, 0.0
    for index, local in enumerate(blocks):
        lu, pivots, info = dgetrf(local)
        if info != 0:  # a singular block: the whole matrix's own factorisation
            whole = scipy_block_diag(*blocks)
            for k, (layer, row) in enumerate(coupled):
                whole[layer * block + row] += outside[k]
            whole_sign, whole_logdet = np.linalg.slogdet(whole)
            return float(whole_sign), float(whole_logdet)
        diagonal = np.diag(lu)
        swaps = np.count_nonzero(pivots != np.arange(block))
        sign *= float(np.prod(np.sign(diagonal))) * (-1.0) ** swaps
        logdet += float(np.sum(np.log(np.abs(diagonal))))
        mine = [k for k, (layer, _) in enumerate(coupled) if layer == index]
        if mine:
            units = np.zeros((block, len(mine)))
            units[[coupled[k][1] for k in mine], np.arange(len(mine))] = 1.0
            x, _ = dgetrs(lu, pivots, units)
            solved[index * block : (index + 1) * block, mine] = x
    if not coupled:
        return sign, logdet
    small_sign, small_logdet = np.linalg.slogdet(np.eye(len(coupled)) + outside @ solved)
    return sign * float(small_sign), logdet + float(small_logdet)
