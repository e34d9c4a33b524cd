"""The derivation record, its step checks, its numeric checks and the chapter registry.

One chapter result is one :class:`Derivation`: the chapter's assumptions, a list of :class:`Step`
(each a SymPy relation with a one-line reason, each verified on its own), the derived ``result``, the
form ``printed`` in the chapter, a verdict, and a tuple of :class:`Check`, each comparing the
record's own ``result`` (through its numeric twin) with an independent computation that starts from
the model's primitive statement. Records are built lazily, on first use, and cached in memory.
"""

from __future__ import annotations

import difflib
import math
import random
import re
import zlib
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cache, cached_property
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from ._numeric import Constraint, Parameter, Twin

VERDICTS = ("agrees", "erratum", "ambiguous", "definition")
_LABEL = re.compile(r"^(\d+)\.(\d+)([a-z]?)$")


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
    """

    relation: sp.Basic
    reason: str
    premise: bool = False
    using: tuple[tuple[sp.Basic, sp.Basic], ...] = ()
    solves: sp.Basic | None = None
    ode: tuple[sp.Basic, Mapping[sp.Basic, sp.Basic]] | None = None
    spot: Mapping[sp.Symbol, tuple[float, float]] | None = None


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


def zero_test(
    expr: sp.Basic,
    spot: Mapping[sp.Symbol, tuple[float, float]] | None = None,
    draws: int = 24,
) -> tuple[str, str]:
    """Decide whether ``expr`` is zero: ``("symbolic", how)``, ``("numeric", how)`` or ``("failed", why)``.

    A ladder of cheap SymPy simplifications first; where none decides, a numeric spot check at
    ``draws`` random admissible values of the free symbols, evaluated at 30 digits. A matrix is
    zero when every entry is (the weakest entry's verdict is returned).
    """
    expr = sp.sympify(expr).doit()
    if isinstance(expr, sp.MatrixBase):
        verdicts = [zero_test(entry, spot, draws) for entry in expr]
        for wanted in ("failed", "numeric"):
            for status, how in verdicts:
                if status == wanted:
                    return status, f"entry by entry: {how}"
        return "symbolic", f"entry by entry ({len(verdicts)} entries): {verdicts[0][1]}"
    if expr == 0:
        return "symbolic", "identical"
    for name, transform in (
        ("expand", sp.expand),
        ("cancel", lambda e: sp.cancel(sp.together(e))),
        ("powsimp", lambda e: sp.powsimp(sp.expand(e), force=True)),
        ("simplify", sp.simplify),
    ):
        if name == "simplify" and sp.count_ops(expr) > 400:
            continue
        try:
            reduced = transform(expr)
        except Exception:  # a transform that SymPy cannot carry out decides nothing
            continue
        if reduced == 0 or getattr(sp.sympify(reduced).doit(), "is_ZeroMatrix", False):
            return "symbolic", f"difference vanishes ({name})"
    unevaluated = expr.atoms(sp.Derivative, sp.Integral, sp.Limit) or any(
        isinstance(f, sp.core.function.AppliedUndef) for f in expr.atoms(sp.Function)
    )
    if unevaluated:
        return "failed", f"difference does not vanish: {sp.sstr(expr)}"
    rng = random.Random(20261214)
    worst = 0.0
    for _ in range(draws):
        values = _spot_values(expr.free_symbols, spot, rng)
        terms = [sp.N(term.subs(values), 30) for term in sp.Add.make_args(expr)]
        if not all(term.is_number for term in terms):
            return "failed", f"cannot evaluate {sp.sstr(expr)}"
        # relative to the size of the terms that cancel, so that large values are judged fairly
        scale = max(1.0, sum(abs(complex(term)) for term in terms))
        magnitude = abs(complex(sp.Add(*terms))) / scale
        worst = max(worst, magnitude)
        if not magnitude <= 1e-20:  # also catches a NaN
            return "failed", f"relative difference {magnitude:.3g} at {values}"
    return "numeric", (f"spot check at {draws} random points, relative difference <= {worst:.1e} (30 digits)")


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
        return StepCheck(index, status, f"satisfies {sp.sstr(equation)}: {how}")
    if isinstance(relation, sp.Equality):
        lhs = _substitute(relation.lhs, step.using).doit()
        rhs = _substitute(relation.rhs, step.using).doit()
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


# --------------------------------------------------------------------------------------- checks
@dataclass(frozen=True, eq=False)
class Check:
    """An independent numeric check of a result.

    Parameters
    ----------
    method
        What the independent computation is (solver, primitive statement it starts from).
    run
        ``run(derivation, params) -> (closed, reference)``: the record's own result evaluated
        through its twin, and the independent values, at the same points.
    space
        ``{name: (low, high)}``: the admissible sample space of ``params`` (hypothesis draws here).
    samples
        Parameter sets for the default run of :meth:`Derivation.check`.
    tolerance
        Largest admissible relative error.
    precision
        ``"float64"`` (scipy) or ``"mpmath"`` (30 digits).
    details
        Optional ``details(derivation, params) -> str``: a table (a convergence study, say) shown
        with the report.
    """

    method: str
    run: Callable[[Derivation, Mapping[str, float]], tuple[Any, Any]]
    space: Mapping[str, tuple[float, float]]
    samples: tuple[Mapping[str, float], ...]
    tolerance: float = 1e-8
    precision: str = "float64"
    details: Callable[[Derivation, Mapping[str, float]], str] | None = None


def unevaluated_eq(lhs: Any, rhs: Any) -> sp.Equality:
    """An unevaluated equation: a step whose two sides SymPy already sees as equal stays a step."""
    return sp.Eq(lhs, rhs, evaluate=False)


def sampled_check(
    method: str,
    run: Callable[[Derivation, Mapping[str, float]], tuple[Any, Any]],
    space: Mapping[str, tuple[float, float]],
    *,
    tolerance: float = 1e-8,
    precision: str = "float64",
    extra: tuple[Mapping[str, float], ...] = (),
    draws: int = 3,
    details: Callable[[Derivation, Mapping[str, float]], str] | None = None,
) -> Check:
    """A :class:`Check` whose default samples are ``extra`` plus seeded draws from ``space``."""
    rng = random.Random(zlib.crc32(method.encode()))
    drawn = tuple({name: rng.uniform(low, high) for name, (low, high) in space.items()} for _ in range(draws))
    return Check(method, run, dict(space), tuple(extra) + drawn, tolerance, precision, details)


@dataclass(frozen=True)
class CheckReport:
    """The outcome of one :class:`Check` over its parameter sets."""

    method: str
    parameters: tuple[Mapping[str, float], ...]
    max_rel_error: float
    tolerance: float
    passed: bool
    details: str = ""

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready form: method, max_rel_error, tolerance, passed (and the parameters)."""
        return {
            "method": self.method,
            "max_rel_error": float(f"{self.max_rel_error:.6e}"),
            "tolerance": self.tolerance,
            "passed": self.passed,
            "parameters": [{k: float(f"{v:.12g}") for k, v in sorted(p.items())} for p in self.parameters],
        }


@dataclass(frozen=True)
class Verification:
    """Every check report of one derivation."""

    label: str
    reports: tuple[CheckReport, ...]

    @property
    def passed(self) -> bool:
        """True when every check passed (vacuously for a definition without checks)."""
        return all(r.passed for r in self.reports)

    @property
    def max_rel_error(self) -> float:
        """The worst relative error over all checks (0 when there are none)."""
        return max((r.max_rel_error for r in self.reports), default=0.0)

    def __iter__(self) -> Iterator[CheckReport]:
        return iter(self.reports)

    def __len__(self) -> int:
        return len(self.reports)


def relative_error(closed: Any, reference: Any) -> float:
    """Largest pointwise relative error of ``closed`` against ``reference``.

    Each point is measured against ``max(|reference_i|, 1e-6 max|reference|)`` so that a curve
    passing through zero is judged against its own scale; a NaN anywhere counts as an infinite error.
    """
    if isinstance(reference, list | tuple) and reference and isinstance(reference[0], mpmath.mpf):
        ref = [mpmath.mpf(r) for r in reference]
        val = [mpmath.mpf(v) for v in closed]
        scale = max(abs(r) for r in ref)
        worst = mpmath.mpf(0)
        for v, r in zip(val, ref, strict=True):
            worst = max(worst, abs(v - r) / max(abs(r), scale * mpmath.mpf("1e-6")))
        return float(worst)
    ref = np.atleast_1d(np.asarray(reference, dtype=float))
    val = np.atleast_1d(np.asarray(closed, dtype=float))
    if ref.shape != val.shape:
        val = np.broadcast_to(val, ref.shape)
    if not (np.all(np.isfinite(ref)) and np.all(np.isfinite(val))):
        return math.inf
    scale = float(np.max(np.abs(ref)))
    if scale == 0.0:
        return float(np.max(np.abs(val)))
    return float(np.max(np.abs(val - ref) / np.maximum(np.abs(ref), 1e-6 * scale)))


# --------------------------------------------------------------------------------------- record
@dataclass(frozen=True, eq=False)
class Derivation:
    """One chapter result, derived step by step and checked against independent numerics.

    Attributes
    ----------
    label
        The chapter's equation number (``"1.21"``); a claim in running text takes the number of
        the equation before it plus a letter (``"1.21a"``).
    title, section
        What the result is; the chapter section (``"1.2.4"``).
    assumptions
        The chapter's stated assumptions, as sentences.
    steps
        The derivation, each :class:`Step` verified by :meth:`verify_steps`.
    result
        The derived closed form (a SymPy relation).
    printed
        The form printed in the chapter, transcribed into SymPy as printed, mistakes included.
    verdict
        ``"agrees"``, ``"erratum"``, ``"ambiguous"`` or ``"definition"``.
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
        comparable term by term (a limit against an asymptote, say).
    display
        Optional compact form of ``result`` for documents (matrix notation for a result that is
        checked written out in the entries of general matrices); never used for checking.
    """

    label: str
    title: str
    section: str
    assumptions: tuple[str, ...]
    steps: tuple[Step, ...]
    result: sp.Basic
    printed: sp.Basic
    verdict: str
    note: str = ""
    parameters: tuple[Parameter, ...] = ()
    constraints: tuple[Constraint, ...] = ()
    checks: tuple[Check, ...] = ()
    reading: sp.Basic | None = None
    agreement: Callable[[sp.Basic, sp.Basic], bool] | None = field(default=None, repr=False)
    display: sp.Basic | None = field(default=None, repr=False)

    def __repr__(self) -> str:
        return f"Derivation({self.label!r}, {self.title!r}, verdict={self.verdict!r})"

    def __post_init__(self) -> None:
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict of {self.label} must be one of {VERDICTS}: {self.verdict!r}")
        if not _LABEL.match(self.label):
            raise ValueError(f"label must look like '1.21' or '1.21a': {self.label!r}")
        if self.verdict in ("erratum", "ambiguous") and not self.note:
            raise ValueError(f"{self.label}: an {self.verdict} needs a note")

    # -- the numeric twin ------------------------------------------------------------------------
    @cached_property
    def twin(self) -> Twin | None:
        """The result's right-hand side lambdified, parameters by name (None for a pure relation)."""
        if not self.parameters and not sp.sympify(self.result.rhs).is_number:
            return None
        return Twin(self.result.rhs, self.parameters, self.constraints, label=self.label)

    # -- verification ----------------------------------------------------------------------------
    def verify_steps(self) -> tuple[StepCheck, ...]:
        """Check every step: premise, symbolic (the difference simplifies to zero) or numeric."""
        return _verify_steps_cached(self)

    def check(self, params: Mapping[str, float] | None = None) -> Verification:
        """Compare ``result`` with the independent computations (one report per :class:`Check`).

        With ``params``, every check that takes exactly those names runs at that one point; without,
        each check runs over its default ``samples``.
        """
        reports = []
        for check in self.checks:
            if params is not None and set(params) != set(check.space):
                continue
            sets = (params,) if params is not None else check.samples
            reports.append(self.run_check(check, sets))
        return Verification(self.label, tuple(reports))

    def run_check(self, check: Check, sets: Sequence[Mapping[str, float]]) -> CheckReport:
        """Run one check over the parameter sets ``sets``."""
        worst = 0.0
        details = ""
        for params in sets:
            try:
                with (
                    np.errstate(invalid="raise", divide="raise"),
                    mpmath.workdps(30 if check.precision == "mpmath" else 15),
                ):
                    closed, reference = check.run(self, params)
                    error = relative_error(closed, reference)
            except (ArithmeticError, ValueError, RuntimeError, TypeError) as exc:
                # A result that cannot even be evaluated along the reference fails its check.
                failure = f"{type(exc).__name__} at {dict(params)}: {exc}"
                return CheckReport(check.method, tuple(sets), math.inf, check.tolerance, False, failure)
            worst = max(worst, error)
        if check.details is not None:
            details = check.details(self, sets[0])
        passed = bool(worst <= check.tolerance)
        return CheckReport(check.method, tuple(sets), worst, check.tolerance, passed, details)

    def agrees_with_printed(self) -> bool:
        """Whether ``printed`` (or, for an ambiguous print, ``reading``) matches ``result``."""
        return _agrees_cached(self)


_AGREES: dict[Derivation, bool] = {}
_STEPS: dict[Derivation, tuple[StepCheck, ...]] = {}


def _agrees_cached(derivation: Derivation) -> bool:
    # cached per record (a record is immutable): the comparison may need 30-digit spot checks
    if derivation in _AGREES:
        return _AGREES[derivation]
    printed = derivation.reading if derivation.verdict == "ambiguous" else derivation.printed
    if printed is None:
        value = False
    elif derivation.agreement is not None:
        value = bool(derivation.agreement(derivation.result, printed))
    else:
        value = same_relation(derivation.result, printed, derivation.parameters)
    _AGREES[derivation] = value
    return value


def _verify_steps_cached(derivation: Derivation) -> tuple[StepCheck, ...]:
    if derivation not in _STEPS:
        _STEPS[derivation] = tuple(verify_step(i + 1, step) for i, step in enumerate(derivation.steps))
    return _STEPS[derivation]


def remember(derivation: Derivation, steps: tuple[StepCheck, ...], agrees: bool) -> None:
    """Seed the per-record caches with results computed elsewhere (in a worker process)."""
    _STEPS[derivation] = tuple(steps)
    _AGREES[derivation] = bool(agrees)


def same_relation(result: sp.Basic, printed: sp.Basic, parameters: Sequence[Parameter] = ()) -> bool:
    """Whether two relations say the same thing.

    Compared by difference (``(lhs - rhs)`` of one against the other), else by substituting the
    result (read as ``lhs := rhs``) into the printed relation, symbolically or by a spot check.
    """
    if result == printed:
        return True
    if not (isinstance(result, sp.Equality) and isinstance(printed, sp.Equality)):
        return False
    spot = _spot_ranges(parameters)
    if result.lhs == printed.lhs:
        status, _ = zero_test(result.rhs - printed.rhs, spot)
        return status != "failed"
    if isinstance(result.lhs, sp.Symbol):
        residual = (printed.lhs - printed.rhs).subs(result.lhs, result.rhs)
        status, _ = zero_test(residual, spot)
        return status != "failed"
    status, _ = zero_test((result.lhs - result.rhs) - (printed.lhs - printed.rhs), spot)
    return status != "failed"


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
    """Chapter order: ``1.3 < 1.3a < 1.3b < 1.4 < 1.10``."""
    match = _LABEL.match(label)
    if match is None:
        raise ValueError(f"not a chapter label: {label!r}")
    return int(match.group(1)), int(match.group(2)), match.group(3)


class UnknownLabelError(KeyError):
    """A label that the registry does not hold; its message names the nearest labels."""

    def __init__(self, label: str, nearest: Sequence[str]) -> None:
        self.label = label
        self.nearest = tuple(nearest)
        super().__init__(label)

    def __str__(self) -> str:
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
            cached = cache(builder)
            self._registered[label] = _Entry(label, cached)
            return cached

        return decorate

    def labels(self) -> tuple[str, ...]:
        """Every registered label in chapter order."""
        return tuple(sorted(self._entries, key=label_key))

    def __getitem__(self, label: str | Derivation) -> Derivation:
        if isinstance(label, Derivation):
            label = label.label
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
    label: str,
    title: str,
    section: str,
    relation: sp.Basic,
    reason: str,
    note: str = "",
    assumptions: tuple[str, ...] | None = None,
) -> Derivation:
    """A record the chapter states and nothing derives: one premise step, verdict ``definition``."""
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
    )


#: the modules whose records make up the chapter, imported on the registry's first use
RECORD_MODULES = (
    "morphosym.rod",
    "morphosym.tumour",
    "morphosym.kinematics",
    "morphosym.balance",
    "morphosym.thermodynamics",
    "morphosym.constitutive",
    "morphosym.growth",
    "morphosym.coleman_noll",
)
chapter = Chapter(RECORD_MODULES)
