"""The incremental equations of a pre-stressed incompressible tube, derived with SymPy for any
isotropic energy, in Stroh form y' = M(r) y, and two solvers of their bifurcation problem (T.8, T.9).

Derivation (done once, symbolically): about a state whose principal axes are (r, θ, z), with the
stretches and the pressure p̄ functions of r, the incremental nominal stress of an incompressible
isotropic solid is ṡ_pi = A_piqj ∂u_j/∂x_q + p̄ ∂u_p/∂x_i − ṗ δ_pi, whose moduli in principal axes
are A_iijj, A_ijij and A_ijji = A_jiij (i ≠ j), the rest zero (Ogden's): fifteen functions of r
(:data:`MODULI`). A neo-Hookean solid has A_piqj = µ δ_ij B_pq (:func:`neo_hookean`). Equilibrium is
div ṡ = 0 (first index) and incompressibility div u = 0, all in cylindrical components. The Euler
mode u = (U cos θ sin kz, V sin θ sin kz, W cos θ cos kz), ṗ = Q cos θ sin kz separates them into
three second-order ODEs in r and one first-order constraint, which SymPy solves for (U', V'', W'',
Q'): the state y = (U, V, W, V', W', Q). The tractions on r = const are ṡ_rr, ṡ_rθ, ṡ_rz. The
field equations themselves (gradient, stress law, divergence in cylindrical components) are
:mod:`._increments`', which the plane-strain folding system of :mod:`._plane` is built from too: at
k = 0 this system's (U, V, V', Q) block is that one's at n = 1 (a test holds them to it).

Solvers: shooting (three traction-free solutions from the bore, carried across interfaces by the
continuity of displacement and traction, the 3×3 determinant of the outer face's tractions) and
Chebyshev collocation of y' = M y on each layer with the same boundary and interface rows.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from .._numeric import lambdified
from . import _increments

__all__ = [
    "COEFFICIENTS",
    "MODULI",
    "RATES",
    "Layer",
    "collocation_determinant",
    "neo_hookean",
    "shooting_determinant",
    "stroh_system",
]

#: the incremental moduli in the principal axes (r, θ, z) = (r, t, z) (:data:`._increments.MODULI`)
MODULI = _increments.MODULI
#: the moduli whose r-derivative the radial equilibrium of the increments needs (those of ṡ_ri)
RATES = ("A_rrrr", "A_rrtt", "A_rrzz", "A_rtrt", "A_rzrz", "A_rttr", "A_rzzr")
#: the coefficients a layer supplies at each r: the moduli, p̄, the derivatives of :data:`RATES`, p̄'
COEFFICIENTS = (*MODULI, "pbar", *(f"d{name}" for name in RATES), "dpbar")

Coefficients = Callable[[float], tuple[float, ...]]


def neo_hookean(
    mu: float, b_r: float, db_r: float, b_t: float, b_z: float, pbar: float, dpbar: float
) -> tuple:
    """The coefficients of a neo-Hookean layer, A_piqj = µ δ_ij B_pq (T.8): A_iiii = A_ijij = µ b_i,
    the others zero, then p̄ and the derivatives, in the order of :data:`COEFFICIENTS`."""
    moduli = (mu * b_r, mu * b_t, mu * b_z, 0.0, 0.0, 0.0, mu * b_r, mu * b_t, mu * b_r, mu * b_z)
    moduli += (mu * b_t, mu * b_z, 0.0, 0.0, 0.0)
    rates = (mu * db_r, 0.0, 0.0, mu * db_r, mu * db_r, 0.0, 0.0)
    return (*moduli, pbar, *rates, dpbar)


@dataclass(frozen=True)
class Layer:
    """A layer of the base state: its current radii [inner, outer], a modulus scale and its
    coefficients of :data:`COEFFICIENTS` at r."""

    inner: float
    outer: float
    mu: float
    coefficients: Coefficients


@cache
def stroh_system() -> tuple[Callable[..., np.ndarray], Callable[..., np.ndarray], dict[str, sp.Expr]]:
    """The incremental equations solved for y' = M y, and the face tractions, from SymPy (T.8).

    Returns
    -------
    (matrix, tractions, equations)
        ``matrix(r, k, *coefficients)`` is M (6×6), the coefficients in the order of
        :data:`COEFFICIENTS`; ``tractions(...)`` the 3×6 map from y to (ṡ_rr, ṡ_rθ, ṡ_rz);
        ``equations`` the separated equilibrium and incompressibility.
    """
    r, k = sp.symbols("r k", positive=True)
    theta, z = sp.symbols("theta z", real=True)
    U, V, W, Q = (sp.Function(n)(r) for n in "UVWQ")
    moduli = {name: sp.Function(name)(r) for name in MODULI}
    pb = sp.Function("pbar")(r)
    ur = U * sp.cos(theta) * sp.sin(k * z)
    ut = V * sp.sin(theta) * sp.sin(k * z)
    uz = W * sp.cos(theta) * sp.cos(k * z)
    pdot = Q * sp.cos(theta) * sp.sin(k * z)
    # the field equations in cylindrical components, written once (:mod:`._increments`)
    grad = _increments.gradient({"r": ur, "t": ut, "z": uz}, r, theta, z)
    stress = _increments.nominal_stress(grad, moduli, pb, pdot)
    div = _increments.divergence(stress, r, theta, z)
    div_r, div_t, div_z = div["r"], div["t"], div["z"]
    incompressible = grad[("r", "r")] + grad[("t", "t")] + grad[("z", "z")]
    modes = (
        (div_r, sp.cos(theta) * sp.sin(k * z)),
        (div_t, sp.sin(theta) * sp.sin(k * z)),
        (div_z, sp.cos(theta) * sp.cos(k * z)),
        (incompressible, sp.cos(theta) * sp.sin(k * z)),
    )
    at = {theta: sp.Rational(1, 3), z: sp.Rational(1, 5) / k}
    separated = [sp.expand(e.subs(at) / mode.subs(at)) for e, mode in modes]
    # state symbols and the coefficient symbols
    y = sp.symbols("U V W dV dW Q")
    c = {name: sp.Symbol(name) for name in COEFFICIENTS}
    dU, d2U, d2V, d2W, dQ = sp.symbols("dU d2U d2V d2W dQ")
    replace = {
        sp.Derivative(U, (r, 2)): d2U,
        sp.Derivative(V, (r, 2)): d2V,
        sp.Derivative(W, (r, 2)): d2W,
        sp.Derivative(U, r): dU,
        sp.Derivative(V, r): y[3],
        sp.Derivative(W, r): y[4],
        sp.Derivative(Q, r): dQ,
        sp.Derivative(pb, r): c["dpbar"],
        **{sp.Derivative(moduli[name], r): c[f"d{name}"] for name in RATES},
    }
    functions = {U: y[0], V: y[1], W: y[2], Q: y[5], pb: c["pbar"], **{moduli[n]: c[n] for n in MODULI}}
    plain = [e.subs(replace).subs(functions) for e in separated]
    stray = {str(x) for e in plain for x in e.atoms(sp.Derivative)}
    if stray:  # a modulus differentiated that RATES does not list
        raise RuntimeError(f"the incremental equations need derivatives not supplied: {sorted(stray)}")
    first = sp.solve(plain[3], dU)[0]
    second = sp.diff(first.subs({y[0]: U, y[1]: V, y[2]: W}), r)  # U'' from the constraint
    second = second.subs({sp.Derivative(U, r): first, sp.Derivative(V, r): y[3], sp.Derivative(W, r): y[4]})
    second = second.subs({U: y[0], V: y[1], W: y[2]})
    solved = sp.solve([e.subs({dU: first, d2U: second}) for e in plain[:3]], [dQ, d2V, d2W], dict=True)[0]
    rates = [first, y[3], y[4], solved[d2V], solved[d2W], solved[dQ]]
    matrix = sp.Matrix([[sp.diff(rate, v) for v in y] for rate in rates])
    faces = [stress[("r", "r")], stress[("r", "t")], stress[("r", "z")]]
    face_modes = (sp.cos(theta) * sp.sin(k * z), sp.sin(theta) * sp.sin(k * z), sp.cos(theta) * sp.cos(k * z))
    traction = [
        sp.expand(f.subs(at) / m.subs(at)).subs(replace).subs(functions).subs(dU, first)
        for f, m in zip(faces, face_modes, strict=True)
    ]
    traction_matrix = sp.Matrix([[sp.diff(t, v) for v in y] for t in traction])
    arguments = (r, k, *(c[name] for name in COEFFICIENTS))
    return (
        lambdified(arguments, matrix, "numpy"),
        lambdified(arguments, traction_matrix, "numpy"),
        {"r": separated[0], "theta": separated[1], "z": separated[2], "div u": separated[3]},
    )


def _m(r: float, k: float, layer: Layer) -> np.ndarray:
    matrix, _, _ = stroh_system()
    return np.asarray(matrix(r, k, *layer.coefficients(r)), dtype=float)


def _t(r: float, k: float, layer: Layer) -> np.ndarray:
    _, tractions, _ = stroh_system()
    return np.asarray(tractions(r, k, *layer.coefficients(r)), dtype=float)


def _free_basis(r: float, k: float, layer: Layer) -> np.ndarray:
    _, _, vt = np.linalg.svd(_t(r, k, layer))
    return vt[3:].T


def _across(r: float, k: float, left: Layer, right: Layer, y: np.ndarray) -> np.ndarray:
    """The state on the right of an interface: the same (U, V, W) and the same tractions (``y`` a
    state, or states as columns)."""
    t_left, t_right = _t(r, k, left), _t(r, k, right)
    target = t_left @ y - t_right[:, :3] @ y[:3]
    rest = np.linalg.solve(t_right[:, 3:], target)
    return np.concatenate([y[:3], rest])


def shooting_determinant(layers: Sequence[Layer], k: float) -> float:
    """The normalised determinant of the outer face's tractions of three bore-free solutions (T.8).

    The three solutions are integrated together, as the columns of Y' = M Y (one evaluation of M a
    step for all three; DOP853, rtol 1e-12, atol 1e-14, the error judged over every component)."""
    columns = _free_basis(layers[0].inner, k, layers[0])
    for index, layer in enumerate(layers):
        if index:
            columns = _across(layer.inner, k, layers[index - 1], layer, columns)
        solution = solve_ivp(
            lambda r, v, layer=layer: (_m(r, k, layer) @ v.reshape(6, 3)).ravel(),
            (layer.inner, layer.outer),
            columns.ravel(),
            method="DOP853",
            rtol=1e-12,
            atol=1e-14,
        )
        columns = solution.y[:, -1].reshape(6, 3)
    matrix = _t(layers[-1].outer, k, layers[-1]) @ columns
    return float(np.linalg.det(matrix) / np.prod(np.linalg.norm(matrix, axis=0)))


def _chebyshev(n: int, a: float, b: float) -> tuple[np.ndarray, np.ndarray]:
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.hstack([2.0, np.ones(n - 1), 2.0]) * (-1.0) ** np.arange(n + 1)
    dx = x[:, None] - x[None, :]
    d = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    d -= np.diag(d.sum(axis=1))
    return a + (b - a) * (1.0 - x) / 2.0, -2.0 / (b - a) * d


def collocation_determinant(layers: Sequence[Layer], k: float, n: int = 24) -> float:
    """The scaled determinant of the Chebyshev collocation matrix of y' = M y on every layer, with the
    traction-free faces and the interfaces' continuity replacing one row per component and end."""
    m = n + 1
    block = 6 * m
    size = block * len(layers)
    matrix = np.zeros((size, size))
    grids = []
    for index, layer in enumerate(layers):
        r, d1 = _chebyshev(n, layer.inner, layer.outer)
        grids.append(r)
        base = index * block
        for i in range(6):
            matrix[base + i * m : base + (i + 1) * m, base + i * m : base + (i + 1) * m] += d1
        for p, radius in enumerate(r):
            coefficients = _m(radius, k, layer)
            for i in range(6):
                matrix[base + i * m + p, base + p : base + block : m] -= coefficients[i]

    def put(row: int, layer: int, point: int, values: np.ndarray) -> None:
        matrix[row] = 0.0
        matrix[row, layer * block + point : (layer + 1) * block : m] += values

    first, last = layers[0], layers[-1]
    faces = _t(first.inner, k, first)
    for j in range(3):
        put(j * m, 0, 0, faces[j])  # the bore: components 0–2 of layer 0 at its first point
    faces = _t(last.outer, k, last)
    for j in range(3):
        put((len(layers) - 1) * block + (3 + j) * m + n, len(layers) - 1, n, faces[j])
    for index in range(1, len(layers)):
        left, right = layers[index - 1], layers[index]
        t_left, t_right = _t(left.outer, k, left), _t(right.inner, k, right)
        for j in range(3):  # displacement continuity in the left layer's rows 3–5 at its last point
            row = (index - 1) * block + (3 + j) * m + n
            matrix[row] = 0.0
            matrix[row, (index - 1) * block + j * m + n] = 1.0
            matrix[row, index * block + j * m] = -1.0
        for j in range(3):  # traction continuity in the right layer's rows 0–2 at its first point
            row = index * block + j * m
            matrix[row] = 0.0
            matrix[row, (index - 1) * block + n : index * block : m] += t_left[j]
            matrix[row, index * block : (index + 1) * block : m] -= t_right[j]
    scale = np.linalg.norm(matrix, axis=1)
    sign, logdet = np.linalg.slogdet(matrix / scale[:, None])
    return float(sign * math.exp(logdet / size))


def homogeneous(inner: float, outer: float, lam: float, mu: float) -> list[Layer]:
    """The growth-free tube compressed to λ: b = (1/λ, 1/λ, λ²), p̄ = µ/λ, constant."""
    coefficients = neo_hookean(mu, 1 / lam, 0.0, 1 / lam, lam**2, mu / lam, 0.0)
    return [Layer(inner / math.sqrt(lam), outer / math.sqrt(lam), mu, lambda r: coefficients)]
