"""Hyperelastic stress from a strain energy, (1.48)–(1.49): materials are data, not code paths.

A strain energy ``W`` is a SymPy expression in the invariants :data:`~morphosym.symbols.I1` and
:data:`~morphosym.symbols.I2` (any other symbol is a material constant), so that a user passes their
own. :func:`cauchy_stress` applies (1.48), T = (∂W/∂A) Aᵀ − p 1, by the chain rule through the
invariants of B = A Aᵀ; :func:`uniaxial_stress` eliminates p for uniaxial tension with free lateral
faces. :func:`parse_energy` reads an energy written as text without executing it: the text is parsed
into a Python syntax tree, every node is checked against a whitelist, and the SymPy expression is
built from the tree by hand (no ``eval``, no ``sympify`` of the string).
"""

from __future__ import annotations

import ast
import math
import re
from collections.abc import Mapping
from typing import Any

import numpy as np
import sympy as sp

from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter, definition
from .._numeric import Parameter
from ..symbols import A11 as _A11  # the axial entry of a diagonal A
from ..symbols import A22 as _A22  # a lateral entry
from ..symbols import I1, I2, W_1, alpha, gamma, l, lambda_, mu, p_lagrange, s, sigma, t
from ..symbols import T11 as _T11  # the axial entry of the Cauchy stress
from ..symbols import T22 as _T22  # a lateral entry
from ..symbols import A_mat as _A  # the elastic deformation gradient
from ..symbols import T_mat as _T  # the Cauchy stress
from ..symbols import W_A_mat as _DW_DA  # ∂W/∂A
from ..symbols import W_of as _W_OF
from ..symbols import W_value as _W

__all__ = [
    "ENERGIES",
    "cauchy_stress",
    "fung",
    "gent",
    "mooney_rivlin",
    "neo_hookean",
    "numeric_uniaxial",
    "parse_energy",
    "uniaxial_stress",
]

#: kinematic symbols a strain energy must not contain: it depends on A only through I1, I2
_KINEMATIC = frozenset({alpha, lambda_, gamma, s, l, t, p_lagrange})


#: the bounds on a strain energy that keep the symbolic pipeline quick (see :func:`_energy`)
MAX_DEGREE = 12
MAX_OPERATIONS = 120


# ------------------------------------------------------------------------------------ the energies
def _constant(value: Any, name: str, default: str, positive: bool = True) -> sp.Expr:
    """A material constant given to an energy's constructor: a number (finite, > 0 where it must be)
    or a SymPy expression of constants; never text, which goes through :func:`parse_energy` only."""
    if value is None:
        return sp.Symbol(default, positive=True)
    if isinstance(value, sp.Basic):
        if not isinstance(value, sp.Expr) or value.free_symbols & {I1, I2, *_KINEMATIC}:
            raise ValueError(f"parameter {name!r} must be a constant, not an expression of the deformation")
        if not value.is_number:
            return value
        number = complex(value)
        if number.imag or not math.isfinite(number.real) or (positive and number.real <= 0):
            where = "(0, inf)" if positive else "(-inf, inf)"
            raise ValueError(f"parameter {name!r} must be real, finite and in {where}; got {value}")
        return value  # an exact number stays exact
    if isinstance(value, str | bytes) or not isinstance(value, int | float | np.integer | np.floating):
        raise ValueError(
            f"parameter {name!r} must be a number or a SymPy expression; got {type(value).__name__} "
            "(text goes through parse_energy)"
        )
    number = float(value)
    if not math.isfinite(number) or (positive and number <= 0):
        where = "(0, inf)" if positive else "(-inf, inf)"
        raise ValueError(f"parameter {name!r} must be finite and in {where}; got {value!r}")
    return sp.nsimplify(number, rational=True) if number == int(number) else sp.Float(number)


def neo_hookean(mu: sp.Expr | float | None = None) -> sp.Expr:
    """Neo-Hookean energy W = µ/2 (I1 − 3), µ the shear modulus; the chapter's is µ (I1 − 3) (1.49).

    Parameters
    ----------
    mu : expression or float, optional
        Shear modulus; default the symbol µ.

    Returns
    -------
    sympy.Expr
        W in I1. Its uniaxial law is σ = µ (α² − 1/α), the law of §1.2.
    """
    modulus = _constant(mu, "mu", "mu")
    return modulus / 2 * (I1 - 3)


def mooney_rivlin(c1: sp.Expr | float | None = None, c2: sp.Expr | float | None = None) -> sp.Expr:
    """Mooney–Rivlin energy W = C1 (I1 − 3) + C2 (I2 − 3) (1.49).

    Parameters
    ----------
    c1, c2 : expression or float, optional
        Material constants; default the symbols C1, C2.

    Returns
    -------
    sympy.Expr
        W in I1, I2; shear modulus 2 (C1 + C2).
    """
    first = _constant(c1, "c1", "C1", positive=False)
    second = _constant(c2, "c2", "C2", positive=False)
    return first * (I1 - 3) + second * (I2 - 3)


def gent(mu: sp.Expr | float | None = None, jm: sp.Expr | float | None = None) -> sp.Expr:
    """Gent energy W = −µ Jm/2 ln(1 − (I1 − 3)/Jm), limiting chain extensibility Jm (1.49).

    Parameters
    ----------
    mu, jm : expression or float, optional
        Shear modulus and extensibility limit; default the symbols µ, J_m.

    Returns
    -------
    sympy.Expr
        W in I1; neo-Hookean as Jm → ∞.
    """
    modulus = _constant(mu, "mu", "mu")
    limit = _constant(jm, "jm", "J_m")
    return -modulus * limit / 2 * sp.log(1 - (I1 - 3) / limit)


def fung(c: sp.Expr | float | None = None, b: sp.Expr | float | None = None) -> sp.Expr:
    """Fung-type exponential energy W = c/(2b) (e^{b (I1 − 3)} − 1) (1.49).

    Parameters
    ----------
    c, b : expression or float, optional
        Stiffness and exponential stiffening; default the symbols c, b_F.

    Returns
    -------
    sympy.Expr
        W in I1; shear modulus c, neo-Hookean as b → 0.
    """
    stiffness = _constant(c, "c", "c")
    rate = _constant(b, "b", "b_F")
    return stiffness / (2 * rate) * (sp.exp(rate * (I1 - 3)) - 1)


ENERGIES = {"neo-hookean": neo_hookean, "mooney-rivlin": mooney_rivlin, "gent": gent, "fung": fung}


def _energy(W: Any) -> sp.Expr:
    """``W`` as a validated strain energy, or a ValueError saying what is wrong with it."""
    if isinstance(W, str):
        raise ValueError("parameter 'W' must be a SymPy expression; for text use parse_energy(text) first")
    if not isinstance(W, sp.Expr):
        raise ValueError(f"parameter 'W' must be a SymPy expression in I1, I2; got {type(W).__name__}")
    if isinstance(W, sp.MatrixBase) or not W.is_commutative:
        raise ValueError("parameter 'W' must be a scalar expression in I1, I2")
    kinematic = sorted(str(x) for x in W.free_symbols & _KINEMATIC)
    if kinematic:
        raise ValueError(
            f"parameter 'W' must depend on the deformation only through the invariants I1, I2; it "
            f"contains {', '.join(kinematic)}"
        )
    if not W.free_symbols & {I1, I2}:
        raise ValueError("parameter 'W' is not a function of the invariants I1, I2 (it contains neither)")
    if W.has(sp.Derivative, sp.Integral):
        raise ValueError("parameter 'W' must be an explicit expression (no derivatives or integrals)")
    if any(isinstance(x, sp.Float) and not math.isfinite(float(x)) for x in W.atoms(sp.Number)) or W.has(
        sp.oo, -sp.oo, sp.zoo, sp.nan
    ):
        raise ValueError("parameter 'W' must have finite constants (no inf or nan)")
    operations = sp.count_ops(W)
    if operations > MAX_OPERATIONS:
        raise ValueError(
            f"parameter 'W' is too large: {operations} operations, the limit is {MAX_OPERATIONS}"
        )
    degree = _degree(W)
    if degree > MAX_DEGREE:
        raise ValueError(
            f"parameter 'W' has degree {degree} in the invariants I1, I2 (counting powers inside functions); "
            f"the limit is {MAX_DEGREE}"
        )
    return W


def _degree(expr: sp.Basic) -> int:
    """The degree of an energy in I1, I2, powers inside functions counted too (exp(I1³) has 3).

    An invariant in an exponent (I1**I2) has no degree: refused.
    """
    if not expr.has(I1, I2):
        return 0
    if expr in (I1, I2):
        return 1
    if isinstance(expr, sp.Pow):
        base, exponent = expr.args
        if exponent.has(I1, I2):
            raise ValueError("parameter 'W' may not have an invariant in an exponent (I1**I2 and the like)")
        if not exponent.is_number:
            raise ValueError("parameter 'W' may have only numeric exponents on the invariants")
        return math.ceil(abs(float(exponent)) * _degree(base))
    if isinstance(expr, sp.Mul):
        return sum(_degree(arg) for arg in expr.args)
    return max(_degree(arg) for arg in expr.args)


# ------------------------------------------------------------------------------------- the stress
def _invariants(B: sp.Matrix) -> tuple[sp.Expr, sp.Expr]:
    first = B.trace()
    return first, (first**2 - (B * B).trace()) / 2


def cauchy_stress(W: sp.Expr, A: Any) -> tuple[sp.Matrix, sp.Symbol]:
    """Cauchy stress T = (∂W/∂A) Aᵀ − p 1 of an incompressible isotropic material (1.48).

    Parameters
    ----------
    W : sympy.Expr
        Strain energy in :data:`~morphosym.symbols.I1`, :data:`~morphosym.symbols.I2` (the
        invariants of B = A Aᵀ); other symbols are material constants.
    A : 3×3 matrix
        The elastic deformation gradient (SymPy or numeric entries), det A = 1.

    Returns
    -------
    (sympy.Matrix, sympy.Symbol)
        T, with the undetermined Lagrange multiplier p (:data:`~morphosym.symbols.p_lagrange`).
        By the chain rule ∂I1/∂A = 2A, ∂I2/∂A = 2(I1 A − B A), so
        T = 2 W₁ B + 2 W₂ (I1 B − B²) − p 1.

    Raises
    ------
    ValueError
        For a W that is not an expression in the invariants, an A that is not 3×3, or a numeric A
        with det A ≠ 1.
    """
    energy = _energy(W)
    matrix = _deformation(A)
    determinant = matrix.det()
    if determinant.is_number and abs(complex(determinant) - 1) > 1e-10:
        raise ValueError(f"parameter 'A' must be incompressible, det A = 1 (1.48); got det A = {determinant}")
    B = matrix * matrix.T
    first, second = _invariants(B)
    w1 = sp.diff(energy, I1).subs({I1: first, I2: second}, simultaneous=True)
    w2 = sp.diff(energy, I2).subs({I1: first, I2: second}, simultaneous=True)
    stress = 2 * w1 * B + 2 * w2 * (first * B - B * B) - p_lagrange * sp.eye(3)
    return stress, p_lagrange


def _deformation(A: Any) -> sp.Matrix:
    """``A`` as a 3×3 SymPy matrix: a SymPy matrix of expressions, or numbers validated as numbers
    (finite, real) before SymPy sees them; never text."""
    if isinstance(A, sp.MatrixBase):
        if A.shape != (3, 3):
            raise ValueError(f"parameter 'A' must be a 3x3 matrix; got shape {A.shape}")
        if any(not isinstance(x, sp.Expr) for x in A) or any(x.is_number and not x.is_finite for x in A):
            raise ValueError("parameter 'A' must have finite real entries")
        return sp.Matrix(A)
    try:
        raw = np.asarray(A, dtype=object)
    except (TypeError, ValueError):
        raise ValueError("parameter 'A' must be a 3x3 matrix of real numbers") from None
    if raw.shape != (3, 3):
        raise ValueError(f"parameter 'A' must be a 3x3 matrix; got shape {raw.shape}")
    entries = []
    for x in raw.flat:
        if isinstance(x, sp.Expr):
            entries.append(x)
            continue
        if isinstance(x, str | bytes | bool) or not isinstance(x, int | float | np.integer | np.floating):
            raise ValueError(f"parameter 'A' must have real numbers as entries; got {type(x).__name__} {x!r}")
        if not math.isfinite(float(x)):
            raise ValueError(f"parameter 'A' must have finite entries; got {x!r}")
        entries.append(sp.Float(float(x)) if float(x) != int(float(x)) else sp.Integer(int(float(x))))
    return sp.Matrix(3, 3, entries)


def uniaxial_stress(W: sp.Expr) -> sp.Expr:
    """Uniaxial tension with free lateral faces: σ(α) from (1.48), p eliminated (1.49).

    Parameters
    ----------
    W : sympy.Expr
        Strain energy in I1, I2.

    Returns
    -------
    sympy.Expr
        σ as a function of the stretch :data:`~morphosym.symbols.alpha`, for A = diag(α, α^−½,
        α^−½) with T22 = T33 = 0: σ = 2 (W₁ + W₂/α)(α² − 1/α).
    """
    energy = _energy(W)
    stress, pressure = cauchy_stress(energy, sp.diag(alpha, 1 / sp.sqrt(alpha), 1 / sp.sqrt(alpha)))
    # T22 = 0 is linear in p with coefficient −1, so p = T22 + p and σ = T11 − T22, p cancelled
    axial = stress[0, 0] - stress[1, 1]
    if axial.has(pressure):
        raise ValueError("the lateral condition T22 = 0 does not determine p for this W")
    # simplify for the printed form, where it is quick; cancel (exact, bounded) otherwise
    return sp.simplify(axial) if sp.count_ops(axial) <= 60 else sp.cancel(axial)


def numeric_uniaxial(W: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """σ(α) of :func:`uniaxial_stress` and W on the same path, for a W with numeric constants (1.48).

    Parameters
    ----------
    W : sympy.Expr
        Strain energy in I1, I2 whose other symbols have all been given values.

    Returns
    -------
    (sympy.Expr, sympy.Expr)
        The law σ(α) and the energy W(α) along A = diag(α, α^−½, α^−½), both in α alone.

    Raises
    ------
    ValueError
        For a W that is not a strain energy, or that still has symbolic constants (named).
    """
    energy = _energy(W)
    extra = sorted(str(x) for x in energy.free_symbols - {I1, I2})
    if extra:
        raise ValueError(
            f"parameter 'W' must have numeric constants; substitute values for {', '.join(extra)}"
        )
    path = {I1: alpha**2 + 2 / alpha, I2: 2 * alpha + 1 / alpha**2}
    return uniaxial_stress(energy), energy.subs(path, simultaneous=True)


# -------------------------------------------------------------------------------- safe parsing
_FUNCTIONS: Mapping[str, Any] = {"exp": sp.exp, "log": sp.log, "sqrt": sp.sqrt, "atan": sp.atan}
_OPERATORS: Mapping[type, Any] = {
    ast.Add: lambda a, b: a + b,
    ast.Sub: lambda a, b: a - b,
    ast.Mult: lambda a, b: a * b,
    ast.Div: lambda a, b: a / b,
    ast.Pow: lambda a, b: a**b,
}
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]{0,15}$")


def parse_energy(text: str, constants: Mapping[str, sp.Symbol] | None = None) -> sp.Expr:
    """Read a strain energy written as text, e.g. ``"mu/2*(I1 - 3)"``, without executing it (1.49).

    Parameters
    ----------
    text : str
        Arithmetic (+ − * / ** and parentheses) on numbers, the invariants I1, I2, material
        constants (plain names, positive symbols) and the functions exp, log, sqrt, atan.
    constants : mapping, optional
        Symbols to use for named constants (default: new positive symbols).

    Returns
    -------
    sympy.Expr
        The validated energy (see :func:`cauchy_stress`).

    Raises
    ------
    ValueError
        For anything else: attribute access, subscripts, calls of other names, keywords, strings,
        lambdas, comprehensions, dunder names, overlong input. Nothing in ``text`` is evaluated.
    """
    if not isinstance(text, str):
        raise ValueError(f"parameter 'text' must be a string; got {type(text).__name__}")
    if len(text) > 500:
        raise ValueError("parameter 'text' is too long for a strain energy (over 500 characters)")
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as error:
        raise ValueError(f"parameter 'text' is not an arithmetic expression: {error.msg}") from None
    named = dict(constants or {})
    known = {"I1": I1, "I2": I2}

    def build(node: ast.AST, depth: int = 0) -> sp.Expr:
        if depth > 50:
            raise ValueError("parameter 'text' is nested too deeply")
        if isinstance(node, ast.Expression):
            return build(node.body, depth + 1)
        if isinstance(node, ast.Constant) and type(node.value) in (int, float):
            return sp.Rational(node.value) if isinstance(node.value, int) else sp.Float(node.value)
        if isinstance(node, ast.Name):
            if node.id in known:
                return known[node.id]
            if node.id in _FUNCTIONS or not _NAME.match(node.id) or node.id.startswith("_"):
                raise ValueError(f"name {node.id!r} is not allowed in a strain energy")
            if node.id not in named:
                named[node.id] = sp.Symbol(node.id, positive=True)
            return named[node.id]
        if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
            left, right = build(node.left, depth + 1), build(node.right, depth + 1)
            if isinstance(node.op, ast.Pow) and right.is_number:
                if abs(float(right)) > 100:
                    raise ValueError("exponents larger than 100 are not allowed in a strain energy")
                if (
                    left.is_number
                    and left != 0
                    and abs(float(right)) * abs(math.log10(abs(float(left)))) > 300
                ):
                    raise ValueError("a numeric power beyond 1e300 is not allowed in a strain energy")
            return _OPERATORS[type(node.op)](left, right)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub | ast.UAdd):
            value = build(node.operand, depth + 1)
            return -value if isinstance(node.op, ast.USub) else value
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in _FUNCTIONS
            and len(node.args) == 1
            and not node.keywords
        ):
            return _FUNCTIONS[node.func.id](build(node.args[0], depth + 1))
        raise ValueError(f"{type(node).__name__} is not allowed in a strain energy: {ast.unparse(node)!r}")

    return _energy(build(tree))


# ===================================================================== §1.3.3 the records


@chapter.register("1.48")
def hyperelastic_stress() -> Derivation:
    """Cauchy stress of an incompressible hyperelastic material, T = (∂W/∂A) Aᵀ − p 1 (1.48)."""
    relation = sp.Eq(_T, _DW_DA * _A.T - p_lagrange * sp.Identity(3), evaluate=False)
    return definition(
        "Hyperelastic Cauchy stress with a pressure",
        "1.3.3",
        relation,
        "the constitutive law of an incompressible hyperelastic solid",
        note="For an isotropic W(I1, I2) of B = A Aᵀ the chain rule (∂I1/∂A = 2A, ∂I2/∂A = 2(I1 A − B A)) "
        "gives T = 2 W₁ B + 2 W₂ (I1 B − B²) − p 1, which the constitutive module evaluates for any W.",
        assumptions=(
            "Hyperelastic and isothermal: W = W(A); incompressible, det A = 1, enforced by the "
            "Lagrange multiplier p.",
        ),
    )


@chapter.register("1.49")
def neo_hookean_energy() -> Derivation:
    """Neo-Hookean strain energy as printed, W = µ (I1 − 3) = µ (α1² + α2² + α3² − 3) (1.49)."""
    stretches = sp.symbols("alpha1:4", positive=True)
    squares = sum(x**2 for x in stretches)
    energy = mu * (I1 - 3)
    return Derivation(
        title="The neo-Hookean strain energy",
        section="1.3.3",
        assumptions=("I1 = tr C = α1² + α2² + α3², C = Aᵀ A, αi the principal elastic stretches.",),
        steps=(
            Step(
                sp.Eq(_W, mu * (squares - 3)),
                "(1.49) as printed, in the principal elastic stretches: W(α1, α2, α3)",
                premise=True,
            ),
            Step(
                sp.Eq(I1, squares),
                "the first invariant of C = Aᵀ A: I1 = tr C = α1² + α2² + α3²",
                premise=True,
            ),
            Step(
                sp.Eq(_W_OF(I1), energy),
                "so W depends on A through I1 alone",
                using=(
                    (_W_OF(I1), _W),
                    (_W, mu * (sum(x**2 for x in stretches) - 3)),
                    (I1, sum(x**2 for x in stretches)),
                ),
                by=(1, 2),
            ),
        ),
        result=sp.Eq(_W_OF(I1), energy),
        printed=sp.Eq(_W_OF(I1), energy),
        verdict="definition",
        note="The usual normalisation is µ/2 (I1 − 3), with µ the shear modulus; with the chapter's "
        "µ (I1 − 3) its µ is half the shear modulus. What this does to the 1D laws: (1.49a).",
    )


def _run_uniaxial_virtual_work(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    import mpmath

    modulus = mpmath.mpf(p["mu"])
    stretches = [mpmath.mpf(p["alpha"]) * (1 + mpmath.mpf(j) / 4) for j in range(4)]

    def energy(x: Any) -> Any:  # (1.49) along uniaxial incompressible stretching, A = diag(x, x^-½, x^-½)
        return modulus * (x**2 + 2 / x - 3)

    # virtual work: the Cauchy stress of an incompressible uniaxial stretch is σ = α dW/dα
    reference = [x * mpmath.diff(energy, x) for x in stretches]
    closed = [d.twin.mp(alpha=x, mu=modulus) for x in stretches]
    return closed, reference


@chapter.register("1.49a")
def neo_hookean_uniaxial() -> Derivation:
    """Uniaxial tension of the neo-Hookean solid (1.49) by (1.48): σ = 2µ (α² − 1/α) (1.49a)."""
    pressure = p_lagrange
    w1 = W_1  # ∂W/∂I1
    lateral = 2 * mu / alpha
    law = 2 * mu * (alpha**2 - 1 / alpha)
    return Derivation(
        title="Neo-Hookean uniaxial law from the 3D theory, and the chapter's three normalisations",
        section="1.3.3",
        assumptions=(
            "(1.48) with W = µ (I1 − 3) (1.49); uniaxial stretch α with free lateral faces, "
            "A = diag(α, α^−½, α^−½) (incompressible).",
        ),
        steps=(
            Step(
                sp.Eq(_T11, 2 * w1 * _A11**2 - pressure),
                "(1.48) for W = W(I1), by the chain rule ∂I1/∂A = 2A: T = 2 W₁ A Aᵀ − p 1; A = diag(A11, "
                "A22, A22), the axial entry",
                premise=True,
            ),
            Step(sp.Eq(_T22, 2 * w1 * _A22**2 - pressure), "and the lateral entry T22 = T33", premise=True),
            Step(sp.Eq(w1, sp.Derivative(_W_OF(I1), I1)), "W₁ := ∂W/∂I1", premise=True),
            Step(
                sp.Eq(w1, mu),
                "for the neo-Hookean energy (1.49)",
                using=((w1, sp.Derivative(_W_OF(I1), I1)), (_W_OF(I1), mu * (I1 - 3))),
                by=(3, "1.49"),
            ),
            Step(sp.Eq(_A11, alpha), "the axial stretch is α", premise=True),
            Step(sp.Eq(_A11 * _A22**2, 1), "incompressible: det A = A11 A22² = 1", premise=True),
            Step(
                sp.Eq(_A22, 1 / sp.sqrt(alpha)),
                "so the lateral stretch is α^−½",
                solves=sp.Eq(_A11 * _A22**2, 1),
                using=((_A11, alpha),),
                by=(6, 5),
            ),
            Step(
                sp.Eq(_T22, lateral - pressure),
                "T22 with W₁ = µ and A22 = α^−½",
                using=((_T22, 2 * w1 * _A22**2 - pressure), (w1, mu), (_A22, 1 / sp.sqrt(alpha))),
                by=(2, 4, 7),
            ),
            Step(sp.Eq(_T22, 0), "free lateral faces: T22 = 0", premise=True),
            Step(
                sp.Eq(pressure, lateral),
                "which fixes the pressure",
                solves=sp.Eq(_T22, lateral - pressure),
                using=((_T22, sp.S.Zero),),
                by=(8, 9),
            ),
            Step(
                sp.Eq(_T11, 2 * mu * alpha**2 - pressure),
                "T11 with W₁ = µ and A11 = α",
                using=((_T11, 2 * w1 * _A11**2 - pressure), (w1, mu), (_A11, alpha)),
                by=(1, 4, 5),
            ),
            Step(sp.Eq(sigma, _T11), "the uniaxial stress σ is the axial Cauchy stress", premise=True),
            Step(
                sp.Eq(sigma, law),
                "the axial stress with p eliminated",
                using=((sigma, _T11), (_T11, 2 * mu * alpha**2 - pressure), (pressure, lateral)),
                by=(12, 11, 10),
            ),
        ),
        result=sp.Eq(sigma, law),
        printed=sp.Eq(sigma, mu * (alpha**2 - 1 / alpha)),
        verdict="erratum",
        note="The chapter uses the symbol µ with three normalisations. With its (1.49) W = µ (I1 − 3), "
        "uniaxial tension gives σ = 2µ (α² − 1/α). §1.2 uses σ = µ (α² − α⁻¹) (1.18b, 1.19, 1.21), "
        "which is W = µ/2 (I1 − 3): µ the shear modulus. The Fig 1.5 caption's σ = µ/3 (α² − 1/α) is "
        "W = µ/6 (I1 − 3): its µ is Young's modulus E = 3 × shear modulus (slope dσ/dα = µ at α = 1). "
        "The three agree if (1.49) reads W = µ/2 (I1 − 3), the usual form, with Fig 1.5's µ equal to 3µ; as "
        "printed, (1.49) is inconsistent with §1.2 by a factor 2.",
        parameters=(
            Parameter(alpha, 0, math.inf, meaning="stretch alpha > 0"),
            Parameter.of(mu),
        ),
        checks=(
            _check(
                "virtual work: σ = α dW/dα along the uniaxial incompressible stretch, W from (1.49), "
                "mpmath diff at 30 digits",
                _run_uniaxial_virtual_work,
                {"alpha": (0.2, 3.0), "mu": (0.1, 10.0)},
                tolerance=1e-25,
                precision="mpmath",
            ),
        ),
    )
