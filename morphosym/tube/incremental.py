"""The incremental equations of a pre-stressed neo-Hookean tube, derived with SymPy, in Stroh form
y' = M(r) y, and two solvers of their bifurcation problem (T.8, T.9).

Derivation (done once, symbolically): the incremental nominal stress of an incompressible
neo-Hookean solid about a state with B = diag(b_r, b_θ, b_z)(r) and pressure p̄(r) is
ṡ_pi = µ b_p ∂u_i/∂x_p + p̄ ∂u_p/∂x_i − ṗ δ_pi (A0_piqj = µ δ_ij B_pq); equilibrium is div ṡ = 0
(first index) and incompressibility div u = 0, all in cylindrical components. The Euler mode
u = (U cos θ sin kz, V sin θ sin kz, W cos θ cos kz), ṗ = Q cos θ sin kz separates them into three
second-order ODEs in r and one first-order constraint, which SymPy solves for (U', V'', W'', Q'):
the state y = (U, V, W, V', W', Q). The tractions on r = const are ṡ_rr, ṡ_rθ, ṡ_rz.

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

__all__ = ["Layer", "collocation_determinant", "shooting_determinant", "stroh_system"]

#: the base state's coefficients a layer supplies at each r: b_r, b_r', b_θ, b_z, p̄, p̄'
Coefficients = Callable[[float], tuple[float, float, float, float, float, float]]


@dataclass(frozen=True)
class Layer:
    """A layer of the base state: its current radii [inner, outer], modulus and coefficients."""

    inner: float
    outer: float
    mu: float
    coefficients: Coefficients


@cache
def stroh_system() -> tuple[Callable[..., np.ndarray], Callable[..., np.ndarray], dict[str, sp.Expr]]:
    """The incremental equations solved for y' = M y, and the face tractions, from SymPy (T.9).

    Returns
    -------
    (matrix, tractions, equations)
        ``matrix(r, k, mu, b_r, db_r, b_θ, b_z, p̄, dp̄)`` is M (6×6); ``tractions(...)`` the 3×6 map
        from y to (ṡ_rr, ṡ_rθ, ṡ_rz); ``equations`` the separated equilibrium and incompressibility.
    """
    r, k, mu = sp.symbols("r k mu", positive=True)
    theta, z = sp.symbols("theta z", real=True)
    U, V, W, Q = (sp.Function(n)(r) for n in "UVWQ")
    br, bt, bz, pb = (sp.Function(n)(r) for n in ("b_r", "b_theta", "b_z", "pbar"))
    ur = U * sp.cos(theta) * sp.sin(k * z)
    ut = V * sp.sin(theta) * sp.sin(k * z)
    uz = W * sp.cos(theta) * sp.cos(k * z)
    pdot = Q * sp.cos(theta) * sp.sin(k * z)
    grad = {
        ("r", "r"): sp.diff(ur, r),
        ("r", "t"): (sp.diff(ur, theta) - ut) / r,
        ("r", "z"): sp.diff(ur, z),
        ("t", "r"): sp.diff(ut, r),
        ("t", "t"): (sp.diff(ut, theta) + ur) / r,
        ("t", "z"): sp.diff(ut, z),
        ("z", "r"): sp.diff(uz, r),
        ("z", "t"): sp.diff(uz, theta) / r,
        ("z", "z"): sp.diff(uz, z),
    }
    b = {"r": br, "t": bt, "z": bz}

    def s(p: str, i: str) -> sp.Expr:
        return mu * b[p] * grad[(i, p)] + pb * grad[(p, i)] - (pdot if p == i else 0)

    div_r = sp.diff(s("r", "r"), r) + sp.diff(s("t", "r"), theta) / r + sp.diff(s("z", "r"), z)
    div_r += (s("r", "r") - s("t", "t")) / r
    div_t = sp.diff(s("r", "t"), r) + sp.diff(s("t", "t"), theta) / r + sp.diff(s("z", "t"), z)
    div_t += (s("r", "t") + s("t", "r")) / r
    div_z = (
        sp.diff(s("r", "z"), r) + sp.diff(s("t", "z"), theta) / r + sp.diff(s("z", "z"), z) + s("r", "z") / r
    )
    incompressible = grad[("r", "r")] + grad[("t", "t")] + grad[("z", "z")]
    modes = (
        (div_r, sp.cos(theta) * sp.sin(k * z)),
        (div_t, sp.sin(theta) * sp.sin(k * z)),
        (div_z, sp.cos(theta) * sp.cos(k * z)),
        (incompressible, sp.cos(theta) * sp.sin(k * z)),
    )
    at = {theta: sp.Rational(1, 3), z: sp.Rational(1, 5) / k}
    separated = [sp.expand(sp.simplify((e / mode).subs(at))) for e, mode in modes]
    # state symbols and the coefficient symbols
    y = sp.symbols("U V W dV dW Q")
    c = sp.symbols("b_r db_r b_theta b_z pbar dpbar")
    dU, d2U, d2V, d2W, dQ = sp.symbols("dU d2U d2V d2W dQ")
    replace = {
        sp.Derivative(U, (r, 2)): d2U,
        sp.Derivative(V, (r, 2)): d2V,
        sp.Derivative(W, (r, 2)): d2W,
        sp.Derivative(U, r): dU,
        sp.Derivative(V, r): y[3],
        sp.Derivative(W, r): y[4],
        sp.Derivative(Q, r): dQ,
        sp.Derivative(br, r): c[1],
        sp.Derivative(pb, r): c[5],
    }
    functions = {U: y[0], V: y[1], W: y[2], Q: y[5], br: c[0], bt: c[2], bz: c[3], pb: c[4]}
    plain = [e.subs(replace).subs(functions) for e in separated]
    first = sp.solve(plain[3], dU)[0]
    second = sp.diff(first.subs({y[0]: U, y[1]: V, y[2]: W}), r)  # U'' from the constraint
    second = second.subs({sp.Derivative(U, r): first, sp.Derivative(V, r): y[3], sp.Derivative(W, r): y[4]})
    second = second.subs({U: y[0], V: y[1], W: y[2]})
    solved = sp.solve([e.subs({dU: first, d2U: second}) for e in plain[:3]], [dQ, d2V, d2W], dict=True)[0]
    rates = [first, y[3], y[4], solved[d2V], solved[d2W], solved[dQ]]
    matrix = sp.Matrix([[sp.diff(rate, v) for v in y] for rate in rates])
    faces = [s("r", "r"), s("r", "t"), s("r", "z")]
    face_modes = (sp.cos(theta) * sp.sin(k * z), sp.sin(theta) * sp.sin(k * z), sp.cos(theta) * sp.cos(k * z))
    traction = [
        sp.expand(sp.simplify((f / m).subs(at))).subs(replace).subs(functions).subs(dU, first)
        for f, m in zip(faces, face_modes, strict=True)
    ]
    traction_matrix = sp.Matrix([[sp.diff(t, v) for v in y] for t in traction])
    arguments = (r, k, mu, *c)
    return (
        lambdified(arguments, matrix, "numpy"),
        lambdified(arguments, traction_matrix, "numpy"),
        {"r": separated[0], "theta": separated[1], "z": separated[2], "div u": separated[3]},
    )


def _m(r: float, k: float, layer: Layer) -> np.ndarray:
    matrix, _, _ = stroh_system()
    return np.asarray(matrix(r, k, layer.mu, *layer.coefficients(r)), dtype=float)


def _t(r: float, k: float, layer: Layer) -> np.ndarray:
    _, tractions, _ = stroh_system()
    return np.asarray(tractions(r, k, layer.mu, *layer.coefficients(r)), dtype=float)


def _free_basis(r: float, k: float, layer: Layer) -> np.ndarray:
    _, _, vt = np.linalg.svd(_t(r, k, layer))
    return vt[3:].T


def _across(r: float, k: float, left: Layer, right: Layer, y: np.ndarray) -> np.ndarray:
    """The state on the right of an interface: the same (U, V, W) and the same tractions."""
    t_left, t_right = _t(r, k, left), _t(r, k, right)
    target = t_left @ y - t_right[:, :3] @ y[:3]
    rest = np.linalg.solve(t_right[:, 3:], target)
    return np.concatenate([y[:3], rest])


def shooting_determinant(layers: Sequence[Layer], k: float) -> float:
    """The normalised determinant of the outer face's tractions of three bore-free solutions."""
    columns = []
    for start in _free_basis(layers[0].inner, k, layers[0]).T:
        y = start
        for index, layer in enumerate(layers):
            if index:
                y = _across(layer.inner, k, layers[index - 1], layer, y)
            solution = solve_ivp(
                lambda r, v, layer=layer: _m(r, k, layer) @ v,
                (layer.inner, layer.outer),
                y,
                method="DOP853",
                rtol=1e-12,
                atol=1e-14,
            )
            y = solution.y[:, -1]
        columns.append(_t(layers[-1].outer, k, layers[-1]) @ y)
    matrix = np.array(columns).T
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
    coefficients = (1 / lam, 0.0, 1 / lam, lam**2, mu / lam, 0.0)
    return [Layer(inner / math.sqrt(lam), outer / math.sqrt(lam), mu, lambda r: coefficients)]
