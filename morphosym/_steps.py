"""A derivation's steps: the relation each asserts, how it is verified on its own, and relations.

A :class:`Step` is one SymPy relation with a one-line reason; :func:`verify_step` checks it on its
own (premise, symbolic, numeric spot check at 30 digits, or failed); :func:`zero_test` is the ladder
that decides whether an expression vanishes. What a step follows from is checked in
:mod:`morphosym._chain`.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import mpmath
import sympy as sp

from ._numeric import lambdified
from .notation import one_line


# --------------------------------------------------------------------------------------- steps
@dataclass(frozen=True, eq=False)
class Step:
    """One step of a derivation: a relation, the reason it holds, and how it is verified.

    Parameters
    ----------
    relation
        A SymPy ``Eq`` (or inequality) that this step asserts.
    reason
        One line: why the step holds (the chapter's words where it gives them).
    premise
        True for an assumption or definition taken from the chapter: stated, not derived, and
        reported as such.
    using
        Substitutions ``(old, new)`` applied in order before the check: the earlier relations
        (read as ``symbol = expression``) that the step rests on.
    solves
        An equation that ``relation``, read as ``lhs := rhs``, must satisfy (a step that solves an
        equation for an unknown).
    ode
        ``(equation, initial conditions)`` that ``relation`` solves (checked with ``checkodesol``).
    spot
        Ranges ``{symbol: (low, high)}`` for the numeric spot check, where the relation holds only
        on part of the symbols' domain (a branch of a ``Piecewise``, say).
    display
        The step's compact form for documents (LaTeX, or a SymPy relation in tensor notation) where
        the relation is checked written out in the entries of general matrices; never checked.
    by
        What a derived step follows from: earlier steps of the same derivation by their number
        (1 is the first step), and other records' results by their label (``"1.20"``). Every
        ``using`` pair, the ``solves`` equation and the ``ode`` must be established by one of
        them, and each must be used (:mod:`morphosym._chain`). A premise names nothing.
    op
        How the step follows from ``by``: one of :data:`OPERATIONS` (``"identity"``: a standard
        identity of algebra or calculus, true on its own, that names nothing).
    every
        For ``op="arbitrary"``: the variable that takes every real value while the rest is held
        fixed (a rate in the Coleman–Noll argument). The step's relation is ``c = 0``, where the
        named inequality is affine in it with coefficient ``c``. For ``op="localise"``: the
        measure (``dV_t``) of the domain that is arbitrary; the step's relation is the named
        relation of integrals over it, read between the integrands.
    """

    relation: sp.Basic
    reason: str
    premise: bool = False
    using: tuple[tuple[sp.Basic, sp.Basic], ...] = ()
    solves: sp.Basic | None = None
    ode: tuple[sp.Basic, Mapping[sp.Basic, sp.Basic]] | None = None
    spot: Mapping[sp.Symbol, tuple[float, float]] | None = None
    display: sp.Basic | str | None = None
    by: tuple[int | str, ...] = ()
    op: str = ""
    every: sp.Symbol | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.by, tuple):
            object.__setattr__(self, "by", tuple(self.by) if isinstance(self.by, list) else (self.by,))
        if self.op and self.op not in OPERATIONS:
            raise ValueError(f"op must be one of {', '.join(OPERATIONS)}: {self.op!r}")

    @property
    def operation(self) -> str:
        """The step's operation: ``op``, else read from its fields (premise, solve, ode, substitute)."""
        if self.op:
            return self.op
        if self.premise:
            return "premise"
        if self.ode is not None:
            return "ode"
        if self.solves is not None:
            return "solve"
        return "substitute" if self.using else "simplify"


#: how a derived step follows from the steps and records it names (Step.op)
OPERATIONS = (
    "substitute",  # put the named equalities (``using``) into an expression and simplify
    "simplify",  # rewrite a named relation (its left side replaced by its right) under the assumptions
    "solve",  # solve a named equation for an unknown (``solves``)
    "ode",  # solve a named differential equation with its initial conditions (``ode``)
    "differentiate",  # differentiate a named relation
    "integrate",  # integrate a named relation
    "limit",  # take a limit of a named relation
    "combine",  # combine several named relations into one
    "arbitrary",  # an inequality affine in a variable that takes every value: its coefficient is 0
    "localise",  # a relation of integrals over every domain: the same relation of the integrands
    "identity",  # a standard identity of algebra or calculus, true on its own: it names nothing
)


@dataclass(frozen=True)
class StepCheck:
    """How one step was verified: ``premise``, ``symbolic``, ``numeric`` (spot check) or ``failed``."""

    index: int
    status: str
    detail: str = ""

    @property
    def passed(self) -> bool:
        """True unless the step failed its check."""
        return self.status != "failed"


def _substitute(expr: sp.Basic, using: Sequence[tuple[sp.Basic, sp.Basic]]) -> sp.Basic:
    for old, new in using:
        expr = expr.subs(old, new)
    return expr


#: operations in an integrand above which a definite integral is integrated term by term
_LONG_INTEGRAND = 30


def _integrate_termwise(integral: sp.Integral) -> sp.Basic:
    """A definite integral of a long sum as the sum of the terms' integrals (linearity), where SymPy
    evaluates every term; else ``integral.doit()``. SymPy's own ``doit`` on a long integrand can
    take half a minute (the tube's T.5 and T.7: 25 s each) where its terms take a second; a short
    integrand is left to ``doit`` (its result, and so the step's report, as before)."""
    if len(integral.limits) != 1 or len(integral.limits[0]) != 3:
        return integral.doit()
    function = integral.function.doit()
    if sp.count_ops(function) <= _LONG_INTEGRAND:
        return integral.doit()
    terms = sp.Add.make_args(sp.expand(function))
    if not 1 < len(terms) <= 64:
        return integral.doit()
    parts = [sp.Integral(term, integral.limits[0]).doit() for term in terms]
    if any(part.has(sp.Integral) for part in parts):
        return integral.doit()
    return sp.Add(*parts)


def _evaluate(expr: Any) -> sp.Basic:
    """``expr.doit()``, definite integrals first term by term (see :func:`_integrate_termwise`)."""
    expr = sp.sympify(expr)
    if isinstance(expr, sp.Basic) and expr.has(sp.Integral):
        expr = expr.replace(lambda e: isinstance(e, sp.Integral), _integrate_termwise)
    return expr.doit()


def _spot_values(
    symbols: set[sp.Symbol], spot: Mapping[sp.Symbol, tuple[float, float]] | None, rng: random.Random
) -> dict[sp.Symbol, sp.Float]:
    values = {}
    for symbol in sorted(symbols, key=str):
        if spot and symbol in spot:
            low, high = spot[symbol]
        elif symbol.is_positive or symbol.is_nonnegative:
            low, high = 0.2, 5.0
        else:
            low, high = -5.0, 5.0
        values[symbol] = sp.Float(rng.uniform(low, high), 30)
    return values


#: the number types that the compiled spot check accepts from mpmath
_MP_NUMBERS = (mpmath.mpf, mpmath.mpc, int)


def _spot_evaluator(
    terms: Sequence[sp.Basic], symbols: set[sp.Symbol]
) -> Callable[[Mapping[sp.Symbol, sp.Float]], list[Any] | None] | None:
    """The terms of a spot check compiled once to mpmath: ``at(values)`` gives each term at 30 digits
    (mpmath's working precision while it runs), or None where a term is no mpmath number (the caller
    then evaluates with SymPy). None where SymPy cannot compile the terms."""
    ordered = sorted(symbols, key=str)
    try:
        compiled = lambdified(ordered, list(terms), "mpmath")
    except Exception:  # a function without an mpmath counterpart: SymPy evaluates
        return None

    def at(values: Mapping[sp.Symbol, sp.Float]) -> list[Any] | None:
        arguments = [mpmath.mpf(values[symbol]) for symbol in ordered]
        with mpmath.workdps(30):
            try:
                numbers = compiled(*arguments)
            except (TypeError, ValueError, ZeroDivisionError):
                raise  # outside the domain, as with SymPy: the caller skips the point
            except Exception:  # anything else the compiled form cannot do: SymPy evaluates
                return None
            if not all(isinstance(n, _MP_NUMBERS) and not isinstance(n, bool) for n in numbers):
                return None
            return [mpmath.mpmathify(n) for n in numbers]

    return at


def _mp_sum(numbers: Sequence[Any]) -> Any:
    with mpmath.workdps(30):
        return mpmath.fsum(numbers)


def _unevaluated(expr: sp.Basic) -> bool:
    """Whether ``expr`` holds what a number cannot stand for: a derivative, an integral, a limit or
    an undefined function."""
    return bool(expr.atoms(sp.Derivative, sp.Integral, sp.Limit)) or any(
        isinstance(f, sp.core.function.AppliedUndef) for f in expr.atoms(sp.Function)
    )


def _concrete(expr: sp.Basic) -> sp.Basic | None:
    """``expr`` with each undefined function f(x, …) replaced by a fixed positive function of its
    arguments (3/2 + exp(x/3 + …)/2, different for each name) and its derivatives evaluated;
    ``None`` where an integral or a limit is left (too slow to evaluate here), or nothing numeric
    remains."""
    if expr.has(sp.Integral, sp.Limit):
        return None
    applied = sorted(
        (f for f in expr.atoms(sp.Function) if isinstance(f, sp.core.function.AppliedUndef)), key=sp.sstr
    )
    if not applied:
        return expr
    replacements = {}
    for f in applied:
        seed = sum(map(ord, f.func.__name__)) % 7 + 2
        arguments = sum((sp.Rational(k + 1, 3 * seed) * x for k, x in enumerate(f.args)), sp.Integer(0))
        replacements[f.func] = sp.Lambda(f.args, sp.Rational(3, 2) + sp.exp(arguments) / 2)
    try:
        concrete = expr.subs({f: replacements[f.func](*f.args) for f in applied}).doit()
    except Exception:  # a substitution SymPy cannot make: no probe
        return None
    return None if _unevaluated(concrete) else concrete


def _branches_vanish(expr: sp.Basic) -> str:
    """``"every branch vanishes (how)"`` where the Piecewise folded out of ``expr`` is zero on every
    branch by SymPy's simplifications, else ``""``."""
    try:
        folded = sp.piecewise_fold(expr)
    except Exception:  # a Piecewise that cannot be folded decides nothing
        return ""
    if not isinstance(folded, sp.Piecewise):
        return ""
    ways = []
    for branch, _ in folded.args:
        if branch.has(sp.Piecewise):
            return ""
        if not _unevaluated(branch):  # a branch off zero (an impossible combination, say): undecided
            status, why = zero_test(branch, draws=4, symbolic=False)
            if status == "failed" and why.startswith("relative difference"):
                return ""
        for name, transform in (
            ("expand", sp.expand),
            ("cancel", lambda e: sp.cancel(sp.together(e))),
            ("simplify", sp.simplify),
        ):
            try:
                if transform(branch) == 0:
                    ways.append(name)
                    break
            except Exception:  # a transform that SymPy cannot carry out decides nothing
                continue
        else:
            return ""
    return f"difference vanishes on every branch ({', '.join(sorted(set(ways)))})"


#: verdicts of :func:`zero_test` already reached in this process, by expression and arguments: the
#: test is deterministic (seeded draws), and the chain rules and the step checks ask it about the
#: same differences again and again (a third of the calls over the registry are repeats)
_VERDICTS: dict[tuple[Any, ...], tuple[str, str]] = {}
_VERDICTS_MAX = 20000


def zero_test(
    expr: sp.Basic,
    spot: Mapping[sp.Symbol, tuple[float, float]] | None = None,
    draws: int = 24,
    symbolic: bool = True,
) -> tuple[str, str]:
    """Decide whether ``expr`` is zero: ``("symbolic", how)``, ``("numeric", how)`` or ``("failed", why)``.

    A ladder of cheap SymPy simplifications first (skipped with ``symbolic=False``); where none
    decides, a numeric spot check at ``draws`` random admissible values of the free symbols,
    evaluated at 30 digits. A matrix is zero when every entry is (the weakest entry's verdict is
    returned). The verdict is remembered for the same arguments (the draws are seeded, so asking
    again gives the same verdict).
    """
    try:
        key = (expr, tuple(sorted((spot or {}).items(), key=lambda item: sp.sstr(item[0]))), draws, symbolic)
        known = _VERDICTS.get(key)
    except TypeError:  # an unhashable expression or range: decided afresh
        key, known = None, None
    if known is not None:
        return known
    verdict = _zero_test(expr, spot, draws, symbolic)
    if key is not None and len(_VERDICTS) < _VERDICTS_MAX:
        _VERDICTS[key] = verdict
    return verdict


def _zero_test(
    expr: sp.Basic,
    spot: Mapping[sp.Symbol, tuple[float, float]] | None,
    draws: int,
    symbolic: bool,
) -> tuple[str, str]:
    """Decide whether ``expr`` is zero: ``("symbolic", how)``, ``("numeric", how)`` or ``("failed", why)``.

    A ladder of cheap SymPy simplifications first (skipped with ``symbolic=False``); where none
    decides, a numeric spot check at ``draws`` random admissible values of the free symbols,
    evaluated at 30 digits. A matrix is zero when every entry is (the weakest entry's verdict is
    returned).
    """
    expr = _evaluate(expr)
    if isinstance(expr, sp.MatrixBase):
        verdicts = [zero_test(entry, spot, draws, symbolic) for entry in expr]
        for wanted in ("failed", "numeric"):
            for status, how in verdicts:
                if status == wanted:
                    return status, f"entry by entry: {how}"
        return "symbolic", f"entry by entry ({len(verdicts)} entries): {verdicts[0][1]}"
    if expr == 0:
        return "symbolic", "identical"
    if symbolic:
        # a few numeric draws first: a difference that clearly does not vanish is refused before
        # SymPy's slower simplifications are tried (they can only fail on it); where it holds
        # undefined functions, at one concrete positive function each (a counterexample there
        # shows that it does not vanish for every function)
        probe = _concrete(expr)
        if probe is not None:
            status, why = zero_test(probe, spot, draws=4, symbolic=False)
            if status == "failed" and why.startswith("relative difference"):
                return status, why if probe is expr else f"{why} (at concrete functions)"
    for name, transform in (
        ()
        if not symbolic
        else (
            ("expand", sp.expand),
            ("cancel", lambda e: sp.cancel(sp.together(e))),
            ("powsimp", lambda e: sp.powsimp(sp.expand(e), force=True)),
            ("simplify", sp.simplify),
        )
    ):
        if name == "simplify" and sp.count_ops(expr) > 400:
            continue
        if name == "simplify" and expr.has(sp.Piecewise):
            # branch by branch (SymPy's piecewise_simplify is slow and rarely decides more)
            branches = _branches_vanish(expr)
            if branches:
                return "symbolic", branches
            continue
        try:
            reduced = transform(expr)
        except Exception:  # a transform that SymPy cannot carry out decides nothing
            continue
        if reduced == 0 or getattr(sp.sympify(reduced).doit(), "is_ZeroMatrix", False):
            return "symbolic", f"difference vanishes ({name})"
    if _unevaluated(expr):
        return "failed", f"difference does not vanish: {sp.sstr(expr)}"
    rng = random.Random(20261214)
    worst = 0.0
    evaluated = 0
    terms = sp.Add.make_args(expr)
    at = _spot_evaluator(terms, expr.free_symbols)

    def measure(values: dict[sp.Symbol, sp.Float]) -> float | str | None:
        """The relative difference at ``values``; None outside the domain; a message where a
        number cannot be had."""
        try:
            numbers = at(values) if at is not None else None
            compiled = numbers is not None
            if not compiled:  # SymPy evaluates where the compiled terms cannot
                numbers = [sp.N(term.subs(values), 30) for term in terms]
        except (TypeError, ValueError, ZeroDivisionError):
            return None  # a point outside the expression's domain (a comparison made complex): skip it
        if not all(number.is_number for number in numbers if isinstance(number, sp.Basic)):
            return f"cannot evaluate {sp.sstr(expr)}"
        # relative to the size of the terms that cancel, so that large values are judged fairly
        scale = max(1.0, sum(abs(complex(number)) for number in numbers))
        total = _mp_sum(numbers) if compiled else sp.Add(*numbers)
        return abs(complex(total)) / scale

    points = []
    for _ in range(2 * draws):
        if evaluated == draws:
            break
        values = _spot_values(expr.free_symbols, spot, rng)
        magnitude = measure(values)
        if magnitude is None:
            continue
        if isinstance(magnitude, str):
            return "failed", magnitude
        evaluated += 1
        points.append(values)
        worst = max(worst, magnitude)
        if not magnitude <= 1e-20:  # also catches a NaN
            return "failed", f"relative difference {magnitude:.3g} at {values}"
    if evaluated < draws // 2:
        return "failed", f"cannot evaluate {sp.sstr(expr)} at enough random points ({evaluated})"
    how = f"spot check at {evaluated} random points, relative difference <= {worst:.1e} (30 digits)"
    if not expr.has(sp.Piecewise):
        return "numeric", how
    # every branch of every Piecewise sampled: points drawn on for the branches not yet reached
    missed = _branches_missed(expr, points)
    search = random.Random(20261215)
    for _ in range(100 if missed else 0):
        values = _spot_values(expr.free_symbols, spot, search)
        reached = _branches_missed(expr, [values])
        if all(key in reached for key in missed):  # this point takes none of the missed branches
            continue
        magnitude = measure(values)
        if magnitude is None or isinstance(magnitude, str):
            continue
        if not magnitude <= 1e-20:
            return "failed", f"relative difference {magnitude:.3g} at {values} (a branch the draws missed)"
        worst = max(worst, magnitude)
        evaluated += 1
        missed &= reached
        if not missed:
            break
    how = f"spot check at {evaluated} random points, relative difference <= {worst:.1e} (30 digits)"
    if missed and spot:
        return "numeric", f"{how}; {len(missed)} branch(es) not reached within the step's ranges"
    if missed:
        return "numeric", f"{how}; {len(missed)} branch(es) not reached in the sampled ranges"
    return "numeric", f"{how}, every branch reached"


_PIECES: dict[sp.Basic, list[sp.Piecewise]] = {}


def _pieces(expr: sp.Basic) -> list[sp.Piecewise]:
    """The Piecewise in ``expr``, in a fixed order (remembered: the branch search asks again per draw)."""
    expr = sp.sympify(expr)
    if expr not in _PIECES:
        _PIECES[expr] = sorted(expr.atoms(sp.Piecewise), key=sp.sstr)
    return _PIECES[expr]


def _branches_missed(expr: sp.Basic, points: Sequence[Mapping[sp.Symbol, Any]]) -> set[tuple[int, int]]:
    """``(piecewise, branch)`` pairs of the Piecewise in ``expr`` that none of ``points`` takes
    (each point takes the first branch whose condition holds there)."""
    pieces = _pieces(expr)
    missed = {(i, j) for i, piece in enumerate(pieces) for j in range(len(piece.args))}
    for values in points:
        for i, piece in enumerate(pieces):
            for j, (_, condition) in enumerate(piece.args):
                try:
                    holds = bool(condition.xreplace(values))
                except (TypeError, ValueError):
                    break  # a condition that cannot be decided there: no branch counted
                if holds:
                    missed.discard((i, j))
                    break
    return missed


def verify_step(index: int, step: Step) -> StepCheck:
    """Verify one step (see :class:`Step` for the four kinds)."""
    if step.premise:
        return StepCheck(
            index, "premise", "an assumption, definition or modelling statement: stated, not derived"
        )
    relation = step.relation
    if isinstance(relation, sp.logic.boolalg.BooleanAtom):
        return StepCheck(
            index,
            "failed",
            "the relation was evaluated when built: build it unevaluated (Subs, evaluate=False)",
        )
    if step.ode is not None:
        equation, ics = step.ode
        ok, residual = sp.checkodesol(equation, relation)
        if not ok:
            return StepCheck(index, "failed", f"not a solution: residual {residual}")
        fn = relation.lhs
        for point, value in ics.items():
            at = point.args[0]
            start = relation.rhs.subs(fn.args[0], at)
            if sp.simplify(start - value) != 0:
                return StepCheck(index, "failed", f"initial condition {point} = {value} fails")
        return StepCheck(index, "symbolic", "solves the ODE (checkodesol) and its initial condition")
    if step.solves is not None:
        equation = step.solves
        expr = (equation.lhs - equation.rhs).subs(relation.lhs, relation.rhs)
        status, how = zero_test(_substitute(expr, step.using), step.spot)
        return StepCheck(index, status, f"satisfies {one_line(equation)}: {how}")
    if isinstance(relation, sp.Equality):
        lhs = _evaluate(_substitute(relation.lhs, step.using))
        rhs = _evaluate(_substitute(relation.rhs, step.using))
        if lhs == rhs:
            return StepCheck(index, "symbolic", "both sides evaluate to the same expression")
        infinite = (sp.oo, -sp.oo, sp.zoo)
        if any(side.has(*infinite) for side in (lhs, rhs)):
            return StepCheck(index, "failed", f"{sp.sstr(lhs)} != {sp.sstr(rhs)}")
        expr = lhs - rhs
        status, how = zero_test(expr, step.spot)
        return StepCheck(index, status, how)
    if isinstance(relation, sp.core.relational.Relational):
        # An inequality: SymPy decides it from the symbols' assumptions.
        difference = _substitute(relation.lhs - relation.rhs, step.using)
        difference = sp.factor(sp.together(difference))
        decided = {
            sp.StrictGreaterThan: difference.is_positive,
            sp.GreaterThan: difference.is_nonnegative,
            sp.StrictLessThan: difference.is_negative,
            sp.LessThan: difference.is_nonpositive,
        }.get(type(relation))
        if decided:
            return StepCheck(index, "symbolic", "decided from the symbols' assumptions")
        return StepCheck(index, "failed", f"cannot establish {sp.sstr(relation)}")
    return StepCheck(index, "failed", f"unsupported relation {type(relation).__name__}")


def unevaluated_eq(lhs: Any, rhs: Any) -> sp.Equality:
    """An unevaluated equation: a step whose two sides SymPy already sees as equal stays a step."""
    return sp.Eq(lhs, rhs, evaluate=False)


# --------------------------------------------------------------------------------------- relations
_DIRECTION = {
    sp.Equality: ("=", False),
    sp.LessThan: ("<=", False),
    sp.StrictLessThan: ("<", False),
    sp.GreaterThan: ("<=", True),
    sp.StrictGreaterThan: ("<", True),
}


def normal_form(relation: sp.Basic) -> tuple[str, sp.Basic, sp.Basic]:
    """``(kind, small, large)`` with kind ``"="``, ``"<="`` or ``"<"``: ``a >= b`` reads ``b <= a``."""
    entry = _DIRECTION.get(type(relation))
    if entry is None:
        raise TypeError(f"not a relation: {relation!r}")
    kind, swap = entry
    return (kind, relation.rhs, relation.lhs) if swap else (kind, relation.lhs, relation.rhs)


def is_inequality(relation: sp.Basic) -> bool:
    """Whether ``relation`` is one of ≤, <, ≥, >."""
    return type(relation) in _DIRECTION and not isinstance(relation, sp.Equality)
