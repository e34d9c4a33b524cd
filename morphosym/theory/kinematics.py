"""Kinematics and mass of 3D morphoelasticity (§1.3.1, §1.3.2): F = AG, J = J_A J_G, γ = tr(Ġ G⁻¹).

Identities on general 3×3 matrices are verified on matrices of independent symbols (every entry its
own symbol), so that nothing is assumed about symmetry or diagonality; the independent checks use
numpy's determinants and scipy's quadrature on random matrices and a random time-dependent G(t).
"""

from __future__ import annotations

import math
import random
import zlib
from collections.abc import Mapping
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter, definition, zero_test
from .._derivation import unevaluated_eq as _eq
from .._numeric import Parameter
from ..symbols import (  # defined once there
    _X,
    J_A,
    J_G,
    A_entries,
    G_dot_entries,
    G_entries,
    J,
    _x,
    growth_rate,
    rho_mass,
    rho_r,
    t,
)
from ..symbols import A_mat as _A_M
from ..symbols import F_mat as _F_M
from ..symbols import G_dot_mat as _GD_M
from ..symbols import G_mat as _G_M
from ..symbols import varphi_of as _phi

__all__: list[str] = []

_INF = math.inf
_G = sp.Matrix(3, 3, G_entries)
_G_DOT = sp.Matrix(3, 3, G_dot_entries)
_A_GENERAL = sp.Matrix(3, 3, A_entries)


@chapter.register("1.33")
def deformation_map() -> Derivation:
    """The deformation map x = φ(X, t) from the initial to the current configuration (1.33)."""
    return definition(
        "Deformation map",
        "1.3.1",
        _eq(_x, _phi(_X, t)),
        "B0 (initial, stress-free) is mapped to Bt (current); φ is assumed invertible.",
        note="Stated; agrees with the printed form. Everything in §1.3 is built on it.",
    )


@chapter.register("1.34")
def deformation_gradient() -> Derivation:
    """The deformation gradient F = ∇_X φ = ∂x/∂X (1.34)."""
    return definition(
        "Deformation gradient",
        "1.3.1",
        _eq(sp.Symbol("F"), sp.Derivative(_phi(_X, t), _X)),
        "F is the gradient of the deformation map with respect to the initial coordinates.",
        note="Stated; agrees with the printed form. F = AG (1.35) splits it.",
    )


@chapter.register("1.35")
def multiplicative_decomposition() -> Derivation:
    """The multiplicative decomposition F = A G into elastic and growth parts (1.35)."""
    return definition(
        "F = AG",
        "1.3.1",
        _eq(_F_M, _A_M * _G_M),
        "G maps B0 to the virtual reference configuration Br, A maps Br to Bt.",
        note="G is in general not the gradient of a map: Br need not fit into Euclidean space.",
    )


def _random_matrices(p: Mapping[str, float], *scales: str) -> list[np.ndarray]:
    """General (non-symmetric) random 3×3 matrices, scale × 1 plus noise, seeded by the sample."""
    rng = np.random.default_rng(zlib.crc32(repr(sorted(p.items())).encode()))
    return [np.eye(3) * p[scale] + 0.5 * rng.standard_normal((3, 3)) for scale in scales]


def _run_jacobian(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    A, G = _random_matrices(p, "scale_A", "scale_G")
    return d.twin(J_A=abs(np.linalg.det(A)), J_G=abs(np.linalg.det(G))), abs(np.linalg.det(A @ G))


@chapter.register("1.35a")
def jacobian_product() -> Derivation:
    """The determinants multiply, J = J_A J_G; J = J_G when incompressible (1.35a)."""
    a, g = _A_GENERAL, _G
    return Derivation(
        title="J = J_A J_G",
        section="1.3.1",
        assumptions=("F = AG (1.35); J = det F, J_A = det A, J_G = det G; A, G general 3×3.",),
        steps=(
            Step(
                _eq((a * g).det(), a.det() * g.det()),
                "det(AG) = det A det G, every entry its own symbol",
                display=r"\det(\mathbf{A}\mathbf{G}) = \det\mathbf{A}\,\det\mathbf{G}",
                op="identity",
            ),
            Step(
                sp.Eq(J, (a * g).det()),
                "J := det F, with F = AG (1.35)",
                display=r"J = \det\mathbf{F} = \det(\mathbf{A}\mathbf{G})",
                premise=True,
            ),
            Step(sp.Eq(J_A, a.det()), "J_A := det A", display=r"J_A = \det\mathbf{A}", premise=True),
            Step(sp.Eq(J_G, g.det()), "J_G := det G", display=r"J_G = \det\mathbf{G}", premise=True),
            Step(
                sp.Eq(J, J_A * J_G),
                "so J = det F = det(AG) = det A det G",
                using=(
                    (J, (a * g).det()),
                    ((a * g).det(), a.det() * g.det()),
                    (J_A, a.det()),
                    (J_G, g.det()),
                ),
                by=(1, 2, 3, 4),
            ),
        ),
        result=sp.Eq(J, J_A * J_G),
        printed=sp.Eq(J, J_A * J_G),
        verdict="agrees",
        parameters=(
            Parameter.of(J_A),
            Parameter.of(J_G),
        ),
        checks=(
            _check(
                "numpy det of the product of random 3×3 matrices A, G",
                _run_jacobian,
                {"scale_A": (0.5, 3.0), "scale_G": (0.5, 3.0)},
            ),
        ),
    )


def _tetrahedron_volume(vertices: np.ndarray) -> float:
    """The volume of a tetrahedron from its six edge lengths alone (the Cayley-Menger determinant),
    evaluated at 40 digits: the determinant cancels by many orders for a small tetrahedron, which
    float64 would lose."""
    with mpmath.workdps(40):
        points = [[mpmath.mpf(float(c)) for c in vertex] for vertex in vertices]
        menger = mpmath.ones(5, 5)
        menger[0, 0] = 0
        for i, u in enumerate(points):
            for j, w in enumerate(points):
                menger[i + 1, j + 1] = mpmath.fsum((a - b) ** 2 for a, b in zip(u, w, strict=True))
        return float(mpmath.sqrt(mpmath.det(menger) / 288))


def _run_mass(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    (A,) = _random_matrices(p, "scale_A")
    rng = np.random.default_rng(zlib.crc32(repr(sorted(p.items())).encode()) + 1)
    # a reference density field, affine in X, and a small tetrahedron of Br carrying its mass
    slope = rng.uniform(-0.3, 0.3, 3) * p["rho_r"]
    vertices = rng.uniform(-1.0, 1.0, 3) + 1e-2 * rng.uniform(-1.0, 1.0, (4, 3))
    centroid = vertices.mean(axis=0)
    density_r = p["rho_r"] + slope @ centroid  # the field's mean over the tetrahedron, exactly
    mass = density_r * _tetrahedron_volume(vertices)  # dM_r = ρ_r dV_r
    # the same material in Bt (an affine map keeps it a tetrahedron): ρ = dM_t/dV_t with dM_t = dM_r,
    # the current volume measured from the current edge lengths, never from A
    density_t = mass / _tetrahedron_volume(vertices @ A.T)
    return d.twin(J_A=abs(np.linalg.det(A)), rho_t=density_t), density_r


@chapter.register("1.36")
def reference_density() -> Derivation:
    """No mass is added by the elastic deformation, so J_A ρ = ρ_r (1.36)."""
    dV_r = sp.Symbol("dV_r", positive=True)
    return Derivation(
        title="Mass from the virtual reference to the current configuration",
        section="1.3.2",
        assumptions=(
            "dM_t = dM_r (no mass added from Br to Bt), dM_t = ρ dV_t, dM_r = ρ_r dV_r, dV_t = J_A dV_r.",
        ),
        steps=(
            Step(_eq(rho_mass * J_A * dV_r, rho_r * dV_r), "dM_t = dM_r with dV_t = J_A dV_r", premise=True),
            Step(
                _eq(J_A * rho_mass, rho_r),
                "divide by dV_r",
                solves=sp.Eq(rho_mass * J_A * dV_r, rho_r * dV_r),
                by=(1,),
            ),
        ),
        result=sp.Eq(rho_r, J_A * rho_mass),
        printed=sp.Eq(J_A * rho_mass, rho_r),
        verdict="agrees",
        note="Agrees. The chapter then takes ρ_r constant in time (and later ρ_r = 1): the new mass "
        "comes in at the reference density, which is what makes (1.39) a statement about G alone.",
        parameters=(
            Parameter.of(J_A),
            Parameter(rho_mass, 0, _INF, meaning="current density rho > 0"),
        ),
        checks=(
            _check(
                "the mass of a small tetrahedron of Br (an affine density field) carried by a random A: "
                "ρ = mass over the current volume, both volumes from edge lengths (Cayley-Menger); J_A = "
                "det A by numpy",
                _run_mass,
                {"scale_A": (0.5, 3.0), "rho_r": (0.1, 10.0)},
                tolerance=1e-9,
            ),
        ),
    )


@chapter.register("1.37")
def mass_balance() -> Derivation:
    """Mass balance with a volumetric source, d/dt ∫_Ωt ρ dV_t = ∫_Ωt ρ γ dV_t (1.37)."""
    dV = sp.Symbol("dV_t", positive=True)
    return definition(
        "Mass balance",
        "1.3.2",
        _eq(sp.Derivative(sp.Integral(rho_mass, dV), t), sp.Integral(rho_mass * growth_rate, dV)),
        "Nutrient uptake is a volumetric source ρ γ; no mass flux through the boundary.",
        note="Stated, the primitive statement of mass balance; (1.39) and the local mass balance used "
        "in (1.41), (1.44), (1.46) follow from it.",
    )


@chapter.register("1.38")
def volume_transform() -> Derivation:
    """Volume elements transform as dV_t = J dV_0 (1.38)."""
    return definition(
        "Volume elements",
        "1.3.2",
        _eq(sp.Symbol("dV_t"), J * sp.Symbol("dV_0")),
        "Change of variables from Ω0 to Ωt.",
        note="Stated; agrees with the printed form. Used to pull (1.37) back to Ω0 in (1.39).",
    )


_RATE = (_G_DOT * _G.inv()).trace()


def _run_growth_rate(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    from scipy.integrate import quad

    rng = random.Random(zlib.crc32(repr(sorted(p.items())).encode()))

    def general() -> np.ndarray:
        return np.array([[rng.uniform(-1, 1) for _ in range(3)] for _ in range(3)])

    # a general start (entries of order one, no structure near the identity) and general rates; a
    # path along which det G stays away from zero (redrawn otherwise), so that every entry and every
    # triple product of det G weighs in the growth rate
    while True:
        start, first, second = general(), general(), general()
        path = np.linspace(0.0, p["T"], 41)
        samples = [np.linalg.det(start + p["c1"] * s * first + p["c2"] * s**2 * second) for s in path]
        if min(abs(v) for v in samples) > 0.2 and all(v * samples[0] > 0 for v in samples):
            break

    def growth(time: float) -> np.ndarray:
        return start + p["c1"] * time * first + p["c2"] * time**2 * second

    def rate(time: float) -> np.ndarray:
        return p["c1"] * first + 2 * p["c2"] * time * second

    def gamma(time: float) -> float:
        entries = dict(zip((s.name for s in G_entries), growth(time).ravel(), strict=True))
        entries.update(zip((s.name for s in G_dot_entries), rate(time).ravel(), strict=True))
        return float(d.twin(**entries))

    ends = [p["T"] * j / 3 for j in range(1, 4)]
    closed = [quad(gamma, 0.0, end, epsabs=1e-15, epsrel=1e-12, limit=200)[0] for end in ends]
    # det G(t) itself: ln J_G(T) − ln J_G(0) is the integral of the growth rate γ = J̇_G/J_G
    origin = math.log(abs(np.linalg.det(growth(0.0))))
    reference = [math.log(abs(np.linalg.det(growth(end)))) - origin for end in ends]
    return closed, reference


def _trace_form(result: sp.Basic, printed: sp.Basic) -> bool:
    """The printed tr(Ġ G⁻¹), in matrix symbols, written out in the entries and compared with the
    result, both sides (the printed relation itself is judged, not a copy of it)."""
    try:
        explicit = printed.subs({_GD_M: _G_DOT, _G_M: _G}).doit()
    except (TypeError, ValueError, AttributeError):
        return False
    if not isinstance(explicit, sp.Equality) or explicit.lhs != result.lhs:
        return False
    return zero_test(result.rhs - explicit.rhs)[0] != "failed"


@chapter.register("1.39")
def growth_rate_from_mass() -> Derivation:
    """The growth rate is γ = tr(Ġ G⁻¹), from (1.37) with J_A ρ = ρ_r constant (1.39)."""
    rho_t, J_t = (sp.Function(name, positive=True)(t) for name in ("rho_t", "J"))
    rhor_t, JG_t = (sp.Function(name, positive=True)(t) for name in ("rho_r", "J_G"))
    JG_dot = sp.Symbol("J_G_dot", real=True)
    adjugate = _G.adjugate()
    chain_rule = sum(
        sp.Derivative(_G.det(), g) * rate for g, rate in zip(G_entries, G_dot_entries, strict=True)
    )
    product = sp.Derivative(rhor_t, t) * JG_t + rhor_t * sp.Derivative(JG_t, t)
    return Derivation(
        title="Growth rate from the mass balance",
        section="1.3.2",
        assumptions=(
            "(1.37) pulled back to the fixed Ω0 with (1.38); Ω0 arbitrary, so the integrands agree.",
            "(1.36) J_A ρ = ρ_r with ρ_r constant in time.",
        ),
        steps=(
            Step(
                _eq(sp.Derivative(rho_t * J_t, t), growth_rate * rho_t * J_t),
                "(1.37) pulled back with dV_t = J dV0 (1.38): d/dt ∫_Ω0 ρ J dV0 = ∫_Ω0 ρ γ J dV0 for every "
                "Ω0, so the integrands agree",
                premise=True,
            ),
            Step(
                _eq(rho_mass * J, rho_r * J_G),
                "ρ J = ρ J_A J_G = ρ_r J_G by (1.35a) and (1.36)",
                using=((J, J_A * J_G), (rho_mass, rho_r / J_A)),
                by=("1.35a", "1.36"),
            ),
            Step(
                _eq(sp.Derivative(rhor_t, t), 0),
                "the new mass comes in at the reference density: ρ_r is constant in time",
                premise=True,
            ),
            Step(_eq(sp.Derivative(rhor_t * JG_t, t), product), "the product rule", op="identity"),
            Step(
                _eq(growth_rate, sp.Derivative(JG_t, t) / JG_t),
                "so ρ_r J̇_G = γ ρ_r J_G: γ = J̇_G/J_G",
                solves=_eq(sp.Derivative(rho_t * J_t, t), growth_rate * rho_t * J_t),
                using=(
                    (rho_t * J_t, rhor_t * JG_t),
                    (sp.Derivative(rhor_t * JG_t, t), product),
                    (sp.Derivative(rhor_t, t), sp.S.Zero),
                ),
                by=(1, 2, 4, 3),
            ),
            Step(_eq(JG_dot, sp.Derivative(JG_t, t)), "J̇_G := dJ_G/dt", premise=True),
            Step(_eq(J_G, _G.det()), "J_G := det G", display=r"J_G = \det\mathbf{G}", premise=True),
            Step(
                _eq(JG_dot, chain_rule),
                "the chain rule, with Ġ_ij = dG_ij/dt",
                display=r"\dot{J}_G = \sum_{i,j}\frac{\partial\det\mathbf{G}}{\partial G_{ij}}\,\dot{G}_{ij}",
                premise=True,
            ),
            Step(
                _eq(chain_rule, (adjugate * _G_DOT).trace()),
                "Jacobi's formula: d(det G)/dt = tr(adj(G) Ġ)",
                display=r"\sum_{i,j}\frac{\partial\det\mathbf{G}}{\partial G_{ij}}\,\dot{G}_{ij}"
                r" = \operatorname{tr}\big(\operatorname{adj}(\mathbf{G})\,\dot{\mathbf{G}}\big)",
                op="identity",
            ),
            Step(
                _eq((adjugate * _G_DOT).trace() / _G.det(), _RATE),
                "and tr(adj(G) Ġ)/det G = tr(G⁻¹ Ġ) = tr(Ġ G⁻¹)",
                display=(
                    r"\frac{\operatorname{tr}\big(\operatorname{adj}(\mathbf{G})\,\dot{\mathbf{G}}\big)}"
                    r"{\det\mathbf{G}} = \operatorname{tr}\big(\mathbf{G}^{-1}\dot{\mathbf{G}}\big)"
                ),
                op="identity",
            ),
            Step(
                sp.Eq(growth_rate, sp.cancel((adjugate * _G_DOT).trace() / _G.det())),
                "γ = J̇_G/J_G with Jacobi's formula, in the entries of G and Ġ",
                display=(
                    r"\gamma = \frac{\dot{J}_G}{J_G} = \frac{\operatorname{tr}\big(\operatorname{adj}"
                    r"(\mathbf{G})\,\dot{\mathbf{G}}\big)}{\det\mathbf{G}}"
                    r" = \operatorname{tr}\big(\dot{\mathbf{G}}\mathbf{G}^{-1}\big)"
                ),
                using=(
                    (growth_rate, sp.Derivative(JG_t, t) / JG_t),
                    (sp.Derivative(JG_t, t), JG_dot),
                    (JG_t, J_G),
                    (JG_dot, chain_rule),
                    (chain_rule, (adjugate * _G_DOT).trace()),
                    (J_G, _G.det()),
                    ((adjugate * _G_DOT).trace() / _G.det(), _RATE),
                ),
                by=(9, 10, 5, 6, 8, 7),
            ),
        ),
        result=sp.Eq(growth_rate, sp.cancel((adjugate * _G_DOT).trace() / _G.det())),
        printed=sp.Eq(growth_rate, sp.Trace(_GD_M * _G_M.inverse())),
        display=sp.Eq(growth_rate, sp.Trace(_GD_M * _G_M.inverse())),
        verdict="agrees",
        agreement=_trace_form,
        note="The result is written out in the entries G_ij, Ġ_ij of general 3×3 matrices (its numeric "
        "twin takes the entries by name); it is tr(Ġ G⁻¹), the printed form.",
        parameters=tuple(Parameter.of(symbol) for symbol in (*G_entries, *G_dot_entries)),
        checks=(
            _check(
                "scipy quad of the formula along G(t) = G0 + c1 t M1 + c2 t² M2 (general random G0, M1, "
                "M2, det G kept away from zero) against ln det G(t) by numpy",
                _run_growth_rate,
                {"c1": (0.2, 1.0), "c2": (0.0, 0.5), "T": (0.2, 1.0)},
            ),
        ),
    )
