"""The generated materials' mathematics, shared by the targets: W made nearly incompressible (1.48, 1.49).

The split is the one of the ``fe`` benchmarks (:func:`morphosym.fe.energy_material`): with the
elastic right Cauchy–Green tensor C = Aᵀ A of A = F G⁻¹ and J = det A = √det C,

    Ψ(C) = W(Ī1, Ī2) + K/2 (J − 1)²,    Ī1 = J^(−2/3) I1,  Ī2 = J^(−4/3) I2,

per unit grown volume, so that P = J_G ∂Ψ/∂A G⁻ᵀ. Here Ψ is differentiated by SymPy in the six
independent entries of the symmetric C: S = 2 ∂Ψ/∂C and ℂ = 4 ∂²Ψ/∂C∂C (the 6 + 21 expressions
that the UMAT's template pushes forward).
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass
from functools import cache

import sympy as sp

from ..symbols import I1, I2
from ..theory.constitutive import ENERGIES, _energy

#: the growth models, as the CLI and the generators name them
LAWS = ("prescribed", "cauchy", "eshelby")

#: the symbol of the bulk modulus in the generated expressions
BULK = sp.Symbol("K_bulk", positive=True)
#: the six independent entries of C, in Voigt order 11, 22, 33, 12, 13, 23
VOIGT = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))
C_ENTRIES = tuple(sp.Symbol(f"C{i + 1}{j + 1}", real=True) for i, j in VOIGT)


def law_name(law: object) -> str:
    """``law`` validated: one of :data:`LAWS`, or a ValueError naming the parameter."""
    if law not in LAWS:
        raise ValueError(f"parameter 'law' must be one of {', '.join(map(repr, LAWS))}; got {law!r}")
    return str(law)


def constants(W: sp.Expr) -> tuple[sp.Symbol, ...]:
    """The material constants of W in the order of the PROPS array (1.49).

    A W with the symbols of one of :data:`morphosym.constitutive.ENERGIES` built with its default
    symbols (``neo_hookean()``, ``gent()``, …) keeps its constructor's parameter order (µ, J_m for
    Gent; C1, C2 for Mooney–Rivlin; c, b_F for Fung); any other W has its constants sorted by name.
    """
    found = W.free_symbols - {I1, I2}
    for build in ENERGIES.values():
        named = tuple(_defaults(build).values())
        if set(named) == found:
            return named
    return tuple(sorted(found, key=lambda s: s.name))


@cache
def _defaults(build: object) -> dict[str, sp.Symbol]:
    """Each parameter of an energy's constructor and the symbol it stands for by default."""
    out = {}
    names = list(inspect.signature(build).parameters)  # type: ignore[arg-type]
    for name in names:
        # the symbol of one parameter: the one that disappears when only it is given a number
        everything = build().free_symbols  # type: ignore[operator]
        fewer = build(**{name: 7}).free_symbols  # type: ignore[operator]
        (symbol,) = everything - fewer
        out[name] = symbol
    return out


def energy(W: object) -> sp.Expr:
    """``W`` validated as a strain energy in I1, I2 (the checks of :mod:`morphosym.constitutive`)."""
    expression = _energy(W)
    for x in expression.free_symbols - {I1, I2}:
        if not x.name.isidentifier():
            raise ValueError(f"parameter 'W': constant {x.name!r} is not a plain name")
    if BULK in expression.free_symbols:
        raise ValueError(f"parameter 'W' may not use the name {BULK.name!r} (the bulk modulus)")
    return expression


def psi(W: sp.Expr) -> sp.Expr:
    """Ψ(C) = W(Ī1, Ī2) + K/2 (J − 1)² in the six entries of C (the ``fe`` split, 1.48)."""
    c11, c22, c33, c12, c13, c23 = C_ENTRIES
    C = sp.Matrix([[c11, c12, c13], [c12, c22, c23], [c13, c23, c33]])
    first = C.trace()
    second = (first**2 - (C * C).trace()) / 2
    J = sp.sqrt(C.det())
    bar = {I1: J ** sp.Rational(-2, 3) * first, I2: J ** sp.Rational(-4, 3) * second}
    return W.subs(bar, simultaneous=True) + BULK / 2 * (J - 1) ** 2


@dataclass(frozen=True)
class Derivatives:
    """Ψ, S = 2 ∂Ψ/∂C (Voigt, 6) and ℂ = 4 ∂²Ψ/∂C∂C (upper triangle of the 6×6, row by row, 21)."""

    psi: sp.Expr
    stress: tuple[sp.Expr, ...]
    tangent: tuple[sp.Expr, ...]


def derivatives(W: sp.Expr) -> Derivatives:
    """Ψ and its first and second derivatives in C, by SymPy (1.48).

    With C's off-diagonal entries as single symbols, ∂Ψ/∂C_IJ = ½ ∂Ψ/∂c_IJ off the diagonal, so
    S_a = 2 ∂Ψ/∂c_a / m_a and ℂ_ab = 4 ∂²Ψ/∂c_a∂c_b / (m_a m_b), m = 1 on the diagonal, 2 off it.
    """
    value = psi(W)
    weights = (1, 1, 1, 2, 2, 2)
    first = [sp.diff(value, c) for c in C_ENTRIES]
    stress = tuple(2 * d / m for d, m in zip(first, weights, strict=True))
    tangent = tuple(
        4 * sp.diff(first[a], C_ENTRIES[b]) / (weights[a] * weights[b]) for a in range(6) for b in range(a, 6)
    )
    return Derivatives(value, stress, tangent)
