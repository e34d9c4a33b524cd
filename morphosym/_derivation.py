"""The derivation record, its step checks, its numeric checks and the chapter registry.

One chapter result is one :class:`Derivation`: the chapter's assumptions, a list of :class:`Step`
(each a SymPy relation with a one-line reason, each verified on its own), the derived ``result``, the
form ``printed`` in the chapter, a verdict, and a tuple of :class:`Check`, each comparing the
record's own ``result`` (through its numeric twin) with an independent computation that starts from
the model's primitive statement. Records are built lazily, on first use, and cached in memory.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import random
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cache, cached_property, wraps
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from ._chain import verify_chain
from ._checks import (
    Check,
    CheckError,
    CheckReport,
    Residual,
    Slack,
    Verification,
    _all_mp,
    relative_error,
    scale_of,
    smallest,
)
from ._numeric import Constraint, Parameter, Twin, branch_coverage, lambdified
from ._steps import (
    Step,
    StepCheck,
    is_inequality,
    normal_form,
    unevaluated_eq,
    verify_step,
    zero_test,
)
from .contents import RECORD_MODULES

__all__ = [
    "Chapter",
    "Derivation",
    "Step",
    "StepCheck",
    "UnknownLabelError",
    "chapter",
    "definition",
    "is_inequality",
    "normal_form",
    "same_relation",
    "unevaluated_eq",
    "verify_step",
    "zero_test",
]

VERDICTS = ("agrees", "erratum", "ambiguous", "definition", "derived")
#: a chapter label (1.21a), or one of morphosym's tube section (T.3), which the chapter lacks
_LABEL = re.compile(r"^(\d+|T)\.(\d+)([a-z]?)$")


def _residual_difference(first: sp.Basic, second: sp.Basic) -> list[sp.Basic]:
    """The differences whose vanishing makes two relations of the same kind say the same thing."""
    kind, small1, large1 = normal_form(first)
    _, small2, large2 = normal_form(second)
    try:
        difference = (large1 - small1) - (large2 - small2)
    except TypeError:  # a named matrix equal to a matrix of entries: compare side by side
        if small1 == small2:
            return [large1 - large2]
        return [small1 - small2] if large1 == large2 else []
    if kind == "=":  # an equation reads the same with its sides exchanged
        return [difference, (large1 - small1) + (large2 - small2)]
    return [difference]


def same_relation(result: sp.Basic, printed: sp.Basic, parameters: Sequence[Parameter] = ()) -> bool:
    """Whether two relations say the same thing: the same kind, the same direction, the same slack.

    Equations are compared by difference (``lhs − rhs`` of one against the other, either way round),
    else by substituting the result (read as ``lhs := rhs``) into the printed relation; inequalities
    by their slack (large side minus small side), so that a reversed inequality never agrees.
    """
    if result == printed:
        return True
    try:
        kind_result, kind_printed = normal_form(result)[0], normal_form(printed)[0]
    except TypeError:
        return False
    if kind_result != kind_printed:
        return False
    spot = _spot_ranges(parameters)
    if kind_result == "=" and result.lhs == printed.lhs:
        return zero_test(result.rhs - printed.rhs, spot)[0] != "failed"
    if kind_result == "=" and isinstance(result.lhs, sp.Symbol):
        residual = (printed.lhs - printed.rhs).subs(result.lhs, result.rhs)
        if zero_test(residual, spot)[0] != "failed":
            return True
    return any(zero_test(diff, spot)[0] != "failed" for diff in _residual_difference(result, printed))


def _named(relation: sp.Basic, result: sp.Basic) -> sp.Basic:
    """``s(S0)`` read as ``s`` where the result names the function's value by a symbol ``s``."""
    names = {symbol.name: symbol for symbol in result.free_symbols if isinstance(symbol, sp.Symbol)}
    applied = {
        f: names[f.func.__name__]
        for f in relation.atoms(sp.core.function.AppliedUndef)
        if f.func.__name__ in names and not result.has(f)
    }
    return relation.xreplace(applied) if applied else relation


def _draw_in(symbol: sp.Symbol, parameter: Parameter | None, rng: random.Random) -> float:
    """A value from the symbol's whole admissible range (its parameter's, else its assumptions'):
    uniform between finite bounds, else a magnitude from 1e-3 to 1e3 from a bound, either sign."""
    if parameter is not None:
        lower, upper = parameter.lower, parameter.upper
    else:
        lower, upper = (0.0, math.inf) if symbol.is_nonnegative else (-math.inf, math.inf)
    if math.isfinite(lower) and math.isfinite(upper):
        return rng.uniform(lower, upper)
    if math.isfinite(lower):
        return lower + 10 ** rng.uniform(-3.0, 3.0)
    if math.isfinite(upper):
        return upper - 10 ** rng.uniform(-3.0, 3.0)
    return rng.choice((-1.0, 1.0)) * 10 ** rng.uniform(-3.0, 3.0)


def branch_points(
    expr: sp.Basic, parameters: Sequence[Parameter] = (), per_branch: int = 4, tries: int = 4000
) -> list[list[dict[sp.Symbol, float]]]:
    """Points in every branch of a ``Piecewise`` (``per_branch`` each, drawn from the symbols' whole
    admissible ranges): a list per branch, in order; an empty list for a branch never reached.
    ``[]`` for an expression without a Piecewise."""
    folded = sp.piecewise_fold(expr) if isinstance(expr, sp.Basic) else expr
    if not isinstance(folded, sp.Piecewise):
        return []
    symbols = sorted(folded.free_symbols, key=str)
    known = {p.symbol: p for p in parameters}
    tests = [lambdified(symbols, condition, "math") for _, condition in folded.args]
    rng = random.Random(20261217)
    found: list[list[dict[sp.Symbol, float]]] = [[] for _ in tests]
    for _ in range(tries):
        values = [_draw_in(symbol, known.get(symbol), rng) for symbol in symbols]
        try:
            branch = next((i for i, test in enumerate(tests) if bool(test(*values))), None)
        except (ValueError, ZeroDivisionError, OverflowError, TypeError):
            continue  # a point where a condition is not real: outside the expression's domain
        if branch is not None and len(found[branch]) < per_branch:
            found[branch].append(dict(zip(symbols, values, strict=True)))
        if all(len(points) >= per_branch for points in found):
            break
    return found


def _on_every_branch(
    differences: Sequence[sp.Basic], result: sp.Basic, parameters: Sequence[Parameter]
) -> str:
    """'' where one of ``differences`` vanishes at points in every branch of the result's Piecewise
    (30 digits), else why not: a branch that the spot check's ranges miss is still compared."""
    branches = branch_points(result.rhs, parameters) if hasattr(result, "rhs") else []
    if not branches:
        return ""
    missing = [i + 1 for i, points in enumerate(branches) if not points]
    if missing:
        return f"no point of the admissible range reaches branch {missing[0]} of the result"
    points = [point for group in branches for point in group]
    best = math.inf
    for difference in differences:
        if not sp.sympify(difference).free_symbols <= set(points[0]):
            continue  # a reading with the sides exchanged keeps the left side's symbol: not a number
        worst = 0.0
        for point in points:
            try:
                terms = [sp.N(term.subs(point), 30) for term in sp.Add.make_args(difference)]
                value = abs(complex(sp.Add(*terms)))
                scale = max(sum(abs(complex(term)) for term in terms), 1e-300)
            except (TypeError, ValueError, ZeroDivisionError):
                worst = math.inf
                break
            worst = max(worst, value / scale)
        if worst <= 1e-20:
            return ""
        best = min(best, worst)
    return f"the last step differs from the result on a branch (relative difference {best:.3g})"


def concludes(
    step: Step,
    result: sp.Basic,
    spot: Mapping[sp.Symbol, tuple[float, float]],
    parameters: Sequence[Parameter] = (),
) -> tuple[str, str]:
    """Whether the last step states exactly the record's result: ``(status, how)``; a result with a
    ``Piecewise`` is compared on every branch, at points drawn from the whole admissible range."""
    relation = _named(step.relation, result)
    if relation == result:
        return "symbolic", "the last step is the result"
    try:
        kind_step, kind_result = normal_form(relation)[0], normal_form(result)[0]
    except TypeError:
        return "failed", "the last step or the result is not a relation"
    if kind_step != kind_result:
        return "failed", f"the last step is a relation '{kind_step}', the result '{kind_result}'"
    differences = _residual_difference(relation, result)
    outcomes = [zero_test(diff, spot) for diff in differences]
    if not outcomes:
        return "failed", "the last step and the result relate different quantities"
    for status, how in outcomes:
        if status != "failed":
            # a spot check's ranges may all fall in one branch: where SymPy did not decide, every
            # branch of the result is compared too
            branch = _on_every_branch(differences, result, parameters) if status == "numeric" else ""
            if branch:
                return "failed", f"the result does not follow from the last step: {branch}"
            return status, f"the last step is the result: {how}"
    return "failed", "the result does not follow from the last step: " + outcomes[0][1]


# --------------------------------------------------------------------------------------- record
@dataclass(frozen=True, eq=False, kw_only=True)
class Derivation:
    """One chapter result, derived step by step and checked against independent numerics.

    Attributes
    ----------
    label
        The chapter's equation number (``"1.21"``); a claim in running text takes the number of
        the equation before it plus a letter (``"1.21a"``). Given once, to the registry
        (``@chapter.register("1.21")``), which stamps it on the record its builder returns.
    title, section
        What the result is; the chapter section (``"1.2.4"``).
    assumptions
        The chapter's stated assumptions, as sentences.
    steps
        The derivation, each :class:`Step` verified by :meth:`verify_steps`; the last one states
        the result (:meth:`verify_conclusion`).
    result
        The derived closed form (a SymPy relation).
    printed
        The form printed in the chapter, transcribed into SymPy as printed, mistakes included;
        None for a result the chapter does not print (verdict ``"derived"``).
    verdict
        ``"agrees"``, ``"erratum"``, ``"ambiguous"``, ``"definition"`` or ``"derived"`` (derived
        here, not printed in the chapter, so there is nothing to agree with).
    note
        For an erratum, what is wrong and the corrected form; for ambiguous, the readings and
        which one is taken; else remarks (text-extraction damage is noted here).
    parameters, constraints
        The admissible inputs of the numeric twin (the free symbols of ``result.rhs``).
    checks
        The independent numeric checks.
    reading
        For an ambiguous print, the reading morphosym takes (it must agree with ``result``).
    agreement
        Optional ``agreement(result, printed) -> bool`` where printed and result are not
        comparable term by term (a limit against an asymptote, say); it must judge the whole
        relation, its kind and direction included.
    display
        Optional compact form of ``result`` for documents (matrix notation for a result that is
        checked written out in the entries of general matrices, named sub-expressions for a long
        one); never used for checking. ``printed_display``: the same for the printed form.
    measured
        The quantity whose values a check's ``(closed, reference)`` reference holds: by default
        the result's left side as built (the name the chapter gives it). Kept apart from
        ``result``, so that the check evaluates the record's own left side through it.
    numerics
        Evaluation forms of the twin, ``(condition, expression)``: where the condition holds, the
        float64 twin evaluates this cancellation-free expression, proved equal to the result at
        30 digits when the twin is built (None: evaluate there in mpmath, at rising precision).
    """

    title: str
    section: str
    assumptions: tuple[str, ...]
    steps: tuple[Step, ...]
    result: sp.Basic
    printed: sp.Basic | None
    verdict: str
    label: str = ""
    note: str = ""
    parameters: tuple[Parameter, ...] = ()
    constraints: tuple[Constraint, ...] = ()
    checks: tuple[Check, ...] = ()
    reading: sp.Basic | None = None
    agreement: Callable[[sp.Basic, sp.Basic], bool] | None = field(default=None, repr=False)
    display: sp.Basic | str | None = field(default=None, repr=False)
    printed_display: sp.Basic | str | None = field(default=None, repr=False)
    measured: sp.Basic | None = field(default=None, repr=False)
    numerics: tuple[tuple[sp.Basic, sp.Basic | None], ...] = field(default=(), repr=False)

    def __repr__(self) -> str:
        return f"Derivation({self.label!r}, {self.title!r}, verdict={self.verdict!r})"

    def __post_init__(self) -> None:
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict of {self.label} must be one of {VERDICTS}: {self.verdict!r}")
        if self.label and not _LABEL.match(self.label):  # "": not yet stamped by the registry
            raise ValueError(f"label must look like '1.21' or '1.21a': {self.label!r}")
        if self.verdict in ("erratum", "ambiguous") and not self.note:
            raise ValueError(f"{self.label}: an {self.verdict} needs a note")
        if (self.verdict == "derived") != (self.printed is None):
            raise ValueError(
                f"{self.label}: a result the chapter does not print has verdict 'derived' and printed "
                "None, and only such a result"
            )
        if self.measured is None and isinstance(self.result, sp.core.relational.Relational):
            object.__setattr__(self, "measured", self.result.lhs)

    # -- the numeric twins -----------------------------------------------------------------------
    @cached_property
    def twin(self) -> Twin | None:
        """The result's right-hand side lambdified, parameters by name (None for a pure relation)."""
        if not self.parameters and not sp.sympify(self.result.rhs).is_number:
            return None
        return Twin(self.result.rhs, self.parameters, self.constraints, label=self.label, forms=self.numerics)

    @cached_property
    def lhs_twin(self) -> Twin:
        """The result's left-hand side lambdified, its symbols by name: what a :class:`Residual`
        or :class:`Slack` check evaluates as the record's own left side."""
        lhs = sp.sympify(self.result.lhs)
        known = {p.symbol: p for p in self.parameters}
        parameters = []
        for symbol in sorted(lhs.free_symbols, key=str):
            if symbol in known:
                parameters.append(known[symbol])
            elif symbol.is_positive:
                parameters.append(Parameter(symbol, 0, math.inf, meaning=f"{symbol.name} > 0"))
            else:
                parameters.append(Parameter(symbol, meaning=f"{symbol.name} (any real)"))
        return Twin(lhs, parameters, label=f"{self.label} (left side)")

    def slack(self, lhs: Any, rhs: Any) -> Any:
        """The slack of the record's inequality from the values of its two sides: ``rhs − lhs``
        for ≤ and <, ``lhs − rhs`` for ≥ and > (non-negative exactly when the relation holds)."""
        if not is_inequality(self.result):
            raise CheckError(f"{self.label}: the result is not an inequality; it has no slack")
        swapped = normal_form(self.result)[1] is not self.result.lhs
        return lhs - rhs if swapped else rhs - lhs

    def _measured_to_lhs(self, reference: Any, mp: bool) -> Any:
        """The record's left side, evaluated at the independent values of the measured quantity."""
        lhs = self.result.lhs
        if lhs == self.measured:
            return reference
        zeta = sp.Dummy("measured")
        expr = sp.sympify(lhs).subs(self.measured, zeta)
        if expr.free_symbols - {zeta} or not expr.has(zeta):
            raise CheckError(
                f"the left side {sp.sstr(lhs)} is not a function of the measured quantity "
                f"{sp.sstr(self.measured)}: the check cannot evaluate it"
            )
        fn = lambdified([zeta], expr, "mpmath" if mp else "numpy")
        if mp:
            if isinstance(reference, list | tuple):
                return [
                    self._measured_to_lhs(r, mp) if isinstance(r, list | tuple) else fn(r) for r in reference
                ]
            if isinstance(reference, mpmath.matrix):
                return reference.apply(fn)
            return fn(reference)
        if isinstance(reference, list | tuple):
            reference = np.asarray(reference, dtype=float)
        return fn(reference)

    # -- verification ----------------------------------------------------------------------------
    def verify_steps(self) -> tuple[StepCheck, ...]:
        """Check every step: premise, symbolic (the difference simplifies to zero) or numeric."""
        return _verify_steps_cached(self)

    def verify_conclusion(self) -> StepCheck:
        """Check that the last step states exactly the result (index 0 in the report)."""
        return _conclusion_cached(self)

    def check(self, params: Mapping[str, float] | None = None) -> Verification:
        """Compare ``result`` with the independent computations (one report per :class:`Check`).

        With ``params``, every check that takes exactly those names runs at that one point; without,
        each check runs over its default ``samples``, which must reach every branch of a
        ``Piecewise`` result. A call that would run no check at all is an error.

        Raises
        ------
        ValueError
            The record has no check (a definition), or no check takes the names in ``params``.
        """
        if not self.checks:
            raise ValueError(
                f"{self.label} has no numeric check: it is a {self.verdict} "
                "(a relation the chapter states, with nothing to compute)"
            )
        reports = []
        for check in self.checks:
            if params is not None and set(params) != set(check.space):
                continue
            sets = (params,) if params is not None else check.samples
            reports.append(self.run_check(check, sets, coverage=params is None))
        if not reports:
            wanted = "; ".join(", ".join(sorted(c.space)) for c in self.checks)
            raise ValueError(
                f"no check of {self.label} takes the parameters {', '.join(sorted(params or {}))}; "
                f"its checks take: {wanted}"
            )
        return Verification(self.label, tuple(reports))

    def run_check(
        self,
        check: Check,
        sets: Sequence[Mapping[str, float]],
        *,
        coverage: bool = False,
        stop_early: bool = False,
    ) -> CheckReport:
        """Run one check over the parameter sets ``sets``.

        ``coverage`` also requires that the sets reach every branch of a ``Piecewise`` twin;
        ``stop_early`` ends at the first parameter set beyond the tolerance (for mutants).
        """
        worst = 0.0
        details = ""
        mp = check.precision == "mpmath"

        def report(error: float, passed: bool, failure: str = "", details: str = "") -> CheckReport:
            return CheckReport(
                check.method,
                tuple(sets),
                error,
                check.tolerance,
                passed,
                details,
                check.precision_text,
                failure,
            )

        try:
            twin = self.twin if not isinstance(self.result.rhs, sp.MatrixBase) else None
        except ValueError as exc:  # a twin that cannot be built (a form that no longer holds, say)
            failure = f"the numeric twin cannot be built: {exc}"
            return report(math.inf, False, failure, failure)
        with branch_coverage() as hits:
            for params in sets:
                try:
                    with np.errstate(invalid="raise", divide="raise"), mpmath.workdps(check.digits):
                        evidence = check.run(self, params)
                        floor = check.atol(params) / check.tolerance if check.atol is not None else 0.0
                        error = self._judge(evidence, check, mp, floor)
                except (ArithmeticError, ValueError, RuntimeError, TypeError, CheckError) as exc:
                    # A result that cannot even be evaluated along the reference fails its check.
                    failure = f"{type(exc).__name__} at {dict(params)}: {exc}"
                    return report(math.inf, False, failure, failure)
                worst = max(worst, error)
                if stop_early and not worst <= check.tolerance:
                    break
        if coverage and twin is not None and twin.branches:
            reached = hits.get(id(twin), set())
            missing = [i for i in range(twin.branches) if i not in reached]
            if missing:
                conditions = "; ".join(f"branch {i + 1} ({sp.sstr(twin.expr.args[i][1])})" for i in missing)
                failure = f"the samples never reach {conditions} of the result"
                return report(worst, False, failure, failure)
        if check.details is not None:
            details = check.details(self, sets[0])
        passed = bool(worst <= check.tolerance)
        return report(worst, passed, "" if passed else "error beyond the tolerance", details)

    def _judge(self, evidence: Any, check: Check, mp: bool, floor: float = 0.0) -> float:
        """The relative error of one piece of evidence (see :mod:`morphosym._checks`)."""
        inequality = is_inequality(self.result)
        if isinstance(evidence, Slack):
            if not inequality:
                raise CheckError("a Slack check judges an inequality; the result is an equation")
            closed, reference = evidence.closed, evidence.reference
            strict = normal_form(self.result)[0] == "<"
            lowest, size = smallest(reference), scale_of(reference)
            if lowest < -check.tolerance * max(size, 1e-300) or (strict and lowest <= 0):
                raise CheckError(
                    f"the independent slack reaches {lowest:.3g}: the states are not admissible, or the "
                    "inequality does not hold"
                )
        elif isinstance(evidence, Residual):
            if inequality:
                raise CheckError("an inequality is judged by its Slack, not a Residual")
            closed, reference = evidence.closed, evidence.reference
        else:
            if inequality:
                raise CheckError("an inequality is judged by its Slack: return Slack(closed, reference)")
            closed, reference = evidence
            reference = self._measured_to_lhs(reference, mp)
        if mp and not (_all_mp(closed) and _all_mp(reference)):
            raise CheckError(
                f"the check declares {check.precision_text} but returned float64 values: the precision "
                "was not kept end to end"
            )
        return relative_error(closed, reference, floor)

    def agrees_with_printed(self) -> bool:
        """Whether ``printed`` (or, for an ambiguous print, ``reading``) matches ``result``.

        False for a result the chapter does not print (verdict ``"derived"``).
        """
        return _agrees_cached(self)


_AGREES: dict[Derivation, bool] = {}
_STEPS: dict[Derivation, tuple[StepCheck, ...]] = {}
_CONCLUSIONS: dict[Derivation, StepCheck] = {}


def _agrees_cached(derivation: Derivation) -> bool:
    # cached per record (a record is immutable): the comparison may need 30-digit spot checks
    if derivation in _AGREES:
        return _AGREES[derivation]
    printed = derivation.reading if derivation.verdict == "ambiguous" else derivation.printed
    if printed is None:
        value = False
    elif derivation.verdict == "definition":
        # a definition restates the chapter's relation: the print must be that relation itself (its
        # integrals over moving domains and unevaluated rates would evaluate away in a comparison)
        value = printed == derivation.result
    elif derivation.agreement is not None:
        value = bool(derivation.agreement(derivation.result, printed))
    else:
        value = same_relation(derivation.result, printed, derivation.parameters)
    _AGREES[derivation] = value
    return value


def _verify_steps_cached(derivation: Derivation) -> tuple[StepCheck, ...]:
    if derivation not in _STEPS:
        _STEPS[derivation] = verify_chain(
            derivation.steps, derivation.result, derivation.verdict, _cite, own=derivation.label
        )
    return _STEPS[derivation]


def _conclusion_cached(derivation: Derivation) -> StepCheck:
    if derivation not in _CONCLUSIONS:
        if not derivation.steps:
            conclusion = StepCheck(0, "failed", "a derivation without steps concludes nothing")
        else:
            last = derivation.steps[-1]
            spot = _spot_ranges(derivation.parameters)
            status, how = concludes(last, derivation.result, spot, derivation.parameters)
            if last.premise and status != "failed":
                if derivation.verdict == "definition":
                    how += " (stated, a premise)"
                else:
                    status = "failed"
                    how = (
                        "the last step is a premise: nothing derives the result (only a definition is stated)"
                    )
            conclusion = StepCheck(0, status, how)
        _CONCLUSIONS[derivation] = conclusion
    return _CONCLUSIONS[derivation]


def _cite(label: str) -> sp.Basic | None:
    """A cited record's result (None where the registry lacks the label)."""
    record = chapter.get(label) if isinstance(label, str) and _LABEL.match(label) else None
    return None if record is None else record.result


def remember(
    derivation: Derivation, steps: tuple[StepCheck, ...], agrees: bool, conclusion: StepCheck | None = None
) -> None:
    """Seed the per-record caches with results computed elsewhere (in a worker process)."""
    _STEPS[derivation] = tuple(steps)
    _AGREES[derivation] = bool(agrees)
    if conclusion is not None:
        _CONCLUSIONS[derivation] = conclusion


def _spot_ranges(parameters: Sequence[Parameter]) -> dict[sp.Symbol, tuple[float, float]]:
    """Spot-check ranges inside each parameter's admissible range (a span of 10 from a finite bound)."""
    ranges = {}
    for p in parameters:
        if math.isfinite(p.lower):
            low = p.lower + 0.1
            high = p.upper if math.isfinite(p.upper) else low + 10.0
        else:
            high = p.upper - 0.1 if math.isfinite(p.upper) else 5.0
            low = high - 10.0
        ranges[p.symbol] = (low, high)
    return ranges


# --------------------------------------------------------------------------------------- registry
def label_key(label: str) -> tuple[int, int, str]:
    """Chapter order: ``1.3 < 1.3a < 1.3b < 1.4 < 1.10``, then the tube's ``T.1 < T.2``."""
    match = _LABEL.match(label)
    if match is None:
        raise ValueError(f"not a chapter label: {label!r}")
    part = 99 if match.group(1) == "T" else int(match.group(1))
    return part, int(match.group(2)), match.group(3)


class UnknownLabelError(KeyError):
    """A label that the registry does not hold; its message names the nearest labels."""

    def __init__(self, label: Any, nearest: Sequence[str]) -> None:
        self.label = label
        self.nearest = tuple(nearest)
        super().__init__(label)

    def __str__(self) -> str:
        if not isinstance(self.label, str):
            return f"a label is a string such as '1.21a' or 'T.3'; got {self.label!r}"
        near = ", ".join(self.nearest) if self.nearest else "none"
        return f"unknown label {self.label!r}; nearest registered labels: {near}"


@dataclass(frozen=True)
class _Entry:
    label: str
    build: Callable[[], Derivation]


class Chapter:
    """The registry of chapter results, in chapter order, built lazily and cached.

    ``chapter["1.21"]`` builds (once) and returns a :class:`Derivation`; iterating yields the
    derivations in chapter order (``labels()`` gives the labels); ``len(chapter)``;
    ``"1.21" in chapter``; :meth:`section` selects by section.
    """

    def __init__(self, modules: tuple[str, ...] = ()) -> None:
        self._registered: dict[str, _Entry] = {}
        self._modules = modules
        self._loaded = False

    @property
    def _entries(self) -> dict[str, _Entry]:
        """The registered builders, after importing the modules that register them (once)."""
        if not self._loaded:
            self._loaded = True  # first: the modules register while they are imported
            import importlib

            for name in self._modules:
                importlib.import_module(name)
        return self._registered

    def register(self, label: str) -> Callable[[Callable[[], Derivation]], Callable[[], Derivation]]:
        """Decorator: register a builder of the derivation ``label`` (cached on first call)."""
        label_key(label)

        def decorate(builder: Callable[[], Derivation]) -> Callable[[], Derivation]:
            if label in self._registered:
                raise ValueError(f"label {label} registered twice")

            @wraps(builder)
            def build() -> Derivation:
                record = builder()
                return dataclasses.replace(record, label=label) if not record.label else record

            cached = cache(build)
            self._registered[label] = _Entry(label, cached)
            return cached

        return decorate

    def builder(self, label: str) -> Callable[[], Derivation]:
        """The registered builder of ``label`` (its docstring cites the label)."""
        entry = self._entries.get(label)
        if entry is None:
            raise UnknownLabelError(label, self.nearest(label))
        return entry.build

    def labels(self) -> tuple[str, ...]:
        """Every registered label in chapter order."""
        return tuple(sorted(self._entries, key=label_key))

    def __getitem__(self, label: str | Derivation) -> Derivation:
        if isinstance(label, Derivation):
            label = label.label
        if not isinstance(label, str):  # None, a number: no label, said as such (not a TypeError deep down)
            raise UnknownLabelError(label, ())
        entry = self._entries.get(label)
        if entry is None:
            raise UnknownLabelError(label, self.nearest(label))
        derivation = entry.build()
        if derivation.label != label:
            raise RuntimeError(f"builder for {label} returned {derivation.label}")
        return derivation

    def __iter__(self) -> Iterator[Derivation]:
        return (self[label] for label in self.labels())

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, label: object) -> bool:
        if isinstance(label, Derivation):
            label = label.label
        return label in self._entries

    def items(self) -> Iterator[tuple[str, Derivation]]:
        """``(label, derivation)`` pairs in chapter order."""
        return ((label, self[label]) for label in self.labels())

    def get(self, label: str, default: Derivation | None = None) -> Derivation | None:
        """The derivation ``label``, or ``default`` when it is not registered."""
        return self[label] if label in self._entries else default

    def __repr__(self) -> str:
        return f"<morphosym chapter: {len(self)} results, {', '.join(self.labels())}>"

    def section(self, section: str) -> tuple[Derivation, ...]:
        """The derivations of a section and its subsections (``"1.2"`` includes ``"1.2.4"``)."""
        return tuple(d for d in self if d.section == section or d.section.startswith(section + "."))

    def nearest(self, label: str, n: int = 3) -> tuple[str, ...]:
        """The ``n`` registered labels nearest to ``label`` (by equation number, else by spelling)."""
        labels = self.labels()
        match = _LABEL.match(label.strip())
        if match:
            target = (int(match.group(1)), int(match.group(2)), match.group(3))

            def distance(other: str) -> tuple[float, ...]:
                c, e, s = label_key(other)
                return (abs(c - target[0]) * 1000 + abs(e - target[1]), s != target[2], s)

            return tuple(sorted(labels, key=distance)[:n])
        return tuple(difflib.get_close_matches(label, labels, n=n, cutoff=0.0))


def definition(
    title: str,
    section: str,
    relation: sp.Basic,
    reason: str,
    note: str = "",
    assumptions: tuple[str, ...] | None = None,
    display: str | None = None,
    *,
    label: str = "",
) -> Derivation:
    """A record the chapter states and nothing derives: one premise step, verdict ``definition``.

    ``display`` is its typeset form where the relation, written out, is no textbook display.
    """
    return Derivation(
        label=label,
        title=title,
        section=section,
        assumptions=assumptions if assumptions is not None else (reason,),
        steps=(Step(relation, reason, premise=True),),
        result=relation,
        printed=relation,
        verdict="definition",
        note=note,
        display=display,
    )


#: the registry; its modules are those of the table of contents (morphosym.contents)
chapter = Chapter(RECORD_MODULES)
