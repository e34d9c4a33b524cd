"""Mutation testing of the registry: alter each result and require its own checks to fail.

A check that cannot tell the record's result from a wrong one proves nothing. For every record that
has checks, :func:`mutants` builds altered results with these operators:

- ``rhs-negated``, ``rhs-x1.1``: the right side negated, or scaled by 11/10;
- ``rhs-tol-<τ>``: the right side scaled by 1 + 100 τ for each check tolerance τ (1e-18 for the
  30-digit checks, 1e-12 for an exact check): a perturbation just above what the check claims to
  resolve;
- ``lhs-x2``: the left side doubled;
- ``relation-flipped``: an inequality reversed (≤ ↔ ≥, < ↔ >);
- ``branch-<i>``: one branch of a ``Piecewise`` result altered on its own (× 11/10, or + 1/10 for a
  zero branch);
- ``swap-<a>-<b>``: two parameters of the same kind (the same assumptions) exchanged.

A mutant is *killed* when one of the record's checks fails on it (its default samples, branch
coverage required); a mutant that is the same relation as the original (see :func:`_equivalent`)
is reported as *equivalent* and never counted as killed; the rest *survived*.
A record whose own checks fail makes its mutants *invalid* (counted as not killed). Whether the
mutant also breaks the conclusion (the last step no longer states the result) is reported beside
it, but only the checks count.
"""

from __future__ import annotations

import dataclasses
import itertools
import os
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import sympy as sp

from ._derivation import Derivation, _residual_difference, _spot_ranges, chapter, zero_test

_FLIP = {
    sp.LessThan: sp.GreaterThan,
    sp.GreaterThan: sp.LessThan,
    sp.StrictLessThan: sp.StrictGreaterThan,
    sp.StrictGreaterThan: sp.StrictLessThan,
}


@dataclass(frozen=True)
class Mutant:
    """An altered result of one record."""

    label: str
    operator: str
    result: sp.Basic


@dataclass(frozen=True)
class MutantOutcome:
    """What the checks made of one mutant."""

    label: str
    operator: str
    status: str  # "killed", "survived" or "equivalent"
    by: str = ""  # the check that failed, or why none did
    conclusion: bool = False  # the conclusion check fails on the mutant too
    printed: bool = False  # the comparison with the chapter's print changes its verdict on the mutant

    @property
    def stages(self) -> tuple[str, ...]:
        """The stages that catch the mutant: ``conclusion`` (the last step no longer states the
        result), ``checks`` (an independent check fails), ``printed form`` (the comparison with the
        print no longer matches the verdict). The steps themselves are the record's and unchanged."""
        caught = (("conclusion", self.conclusion), ("checks", self.status == "killed"))
        return tuple(name for name, hit in (*caught, ("printed form", self.printed)) if hit)


def _relation(kind: type, lhs: sp.Basic, rhs: sp.Basic) -> sp.Basic:
    return kind(lhs, rhs, evaluate=False)


def _same_kind_pairs(d: Derivation) -> list[tuple[sp.Symbol, sp.Symbol]]:
    """Pairs of the twin's parameters with the same assumptions, in name order."""
    rhs_symbols = sp.sympify(d.result.rhs).free_symbols
    groups: dict[tuple, list[sp.Symbol]] = {}
    for p in d.parameters:
        if p.symbol in rhs_symbols:
            groups.setdefault(tuple(sorted(p.symbol.assumptions0.items())), []).append(p.symbol)
    pairs = []
    for members in groups.values():
        pairs += list(itertools.combinations(sorted(members, key=str), 2))
    return sorted(pairs, key=lambda pair: (str(pair[0]), str(pair[1])))


def mutants(d: Derivation) -> list[Mutant]:
    """Every mutant of the record's result (see the module docstring)."""
    result = d.result
    kind, lhs, rhs = type(result), result.lhs, result.rhs
    out = [
        Mutant(d.label, "rhs-negated", _relation(kind, lhs, -rhs)),
        Mutant(d.label, "rhs-x1.1", _relation(kind, lhs, rhs * sp.Rational(11, 10))),
    ]
    for tolerance in sorted({c.tolerance for c in d.checks}):
        # 100 times the tolerance; an exact check (tolerance 0) against a change of 1e-12
        step = (
            sp.Rational(100) * sp.nsimplify(tolerance, rational=True) if tolerance else sp.Rational(1, 10**12)
        )
        out.append(Mutant(d.label, f"rhs-tol-{tolerance:.0e}", _relation(kind, lhs, rhs * (1 + step))))
    out.append(Mutant(d.label, "lhs-x2", _relation(kind, 2 * lhs, rhs)))
    if kind in _FLIP:
        out.append(Mutant(d.label, "relation-flipped", _FLIP[kind](lhs, rhs, evaluate=False)))
    folded = sp.piecewise_fold(rhs) if not isinstance(rhs, sp.MatrixBase) else rhs
    if isinstance(folded, sp.Piecewise):
        for index, (value, _) in enumerate(folded.args):
            altered = value * sp.Rational(11, 10) if value != 0 else sp.Rational(1, 10)
            pieces = [(altered if i == index else e, c) for i, (e, c) in enumerate(folded.args)]
            out.append(
                Mutant(
                    d.label,
                    f"branch-{index + 1}",
                    _relation(kind, lhs, sp.Piecewise(*pieces, evaluate=False)),
                )
            )
    # two exchanges that change the result (a symmetric pair, a k = k a, says nothing); where every
    # pair is symmetric, the first, to be reported as equivalent
    changing: list[Mutant] = []
    symmetric: list[Mutant] = []
    for first, second in _same_kind_pairs(d):
        swapped = sp.sympify(rhs).xreplace({first: second, second: first})
        mutant = Mutant(d.label, f"swap-{first}-{second}", _relation(kind, lhs, swapped))
        (symmetric if _vanishes(swapped - rhs, d) else changing).append(mutant)
        if len(changing) == 2:
            break
    return out + (changing or symmetric[:1])


def _vanishes(expr: sp.Basic, d: Derivation) -> bool:
    """Whether ``expr`` is zero: SymPy's expansion, or 30-digit spot checks where it is a number."""
    expr = sp.sympify(expr)
    if isinstance(expr, sp.MatrixBase):
        return all(_vanishes(entry, d) for entry in expr)
    if expr == 0 or sp.expand(expr) == 0:
        return True
    return not expr.free_symbols and zero_test(expr, draws=1, symbolic=False)[0] != "failed"


def _equivalent(d: Derivation, mutant: Mutant) -> bool:
    """Whether the mutant is the same relation as the result.

    By operator: scaling a side changes nothing only where that side vanishes; a reversed
    inequality, only where its slack vanishes; an exchange of symbols, where SymPy's expansion
    shows the difference to vanish (a product a k = k a). A branch alteration is never equivalent:
    a branch that no sample reaches is a survivor, not an equivalent.
    """
    operator = mutant.operator
    result = d.result
    if operator.startswith("rhs-"):
        return _vanishes(result.rhs, d)
    if operator == "lhs-x2":
        return _vanishes(result.lhs, d)
    if operator == "relation-flipped":
        return _vanishes(result.rhs - result.lhs, d)
    if operator.startswith("swap-"):
        return _vanishes(mutant.result.rhs - result.rhs, d)
    return False


def _concludes_fast(d: Derivation) -> bool:
    """Whether the last step still states the (mutated) result, by 30-digit spot checks."""
    step = d.steps[-1].relation if d.steps else None
    if step is None or type(step) is not type(d.result):
        return step == d.result
    try:
        differences = _residual_difference(step, d.result)
    except TypeError:
        return False
    spot = _spot_ranges(d.parameters)
    return any(zero_test(diff, spot, draws=12, symbolic=False)[0] != "failed" for diff in differences)


def judge(d: Derivation, mutant: Mutant) -> MutantOutcome:
    """Run the record's checks on one mutant (default samples, branch coverage, first failure)."""
    if _equivalent(d, mutant):
        return MutantOutcome(d.label, mutant.operator, "equivalent", "the same relation as the result")
    altered = dataclasses.replace(d, result=mutant.result)
    by = ""
    for check in altered.checks:
        report = altered.run_check(check, check.samples, coverage=True, stop_early=True)
        if not report.passed:
            by = f"{check.method[:60]}: {report.failure or 'error beyond the tolerance'}"[:160]
            break
    status = "killed" if by else "survived"
    printed = d.printed is not None and _agrees_fast(altered) != _agrees_fast(d)
    return MutantOutcome(
        d.label,
        mutant.operator,
        status,
        by or ("every check passed" if d.checks else "the record has no check"),
        not _concludes_fast(altered),
        printed,
    )


def _agrees_fast(d: Derivation) -> bool:
    """Whether the (mutated) result agrees with the print, as the record's own comparison decides."""
    printed = d.reading if d.verdict == "ambiguous" else d.printed
    if printed is None:
        return False
    if d.agreement is not None:
        try:
            return bool(d.agreement(d.result, printed))
        except (TypeError, ValueError, ArithmeticError):
            return False
    try:
        differences = _residual_difference(d.result, printed)
    except TypeError:
        return d.result == printed
    spot = _spot_ranges(d.parameters)
    return any(zero_test(diff, spot, draws=12, symbolic=False)[0] != "failed" for diff in differences)


def _judge_label(label: str) -> list[MutantOutcome]:
    d = chapter[label]
    failing = [c.method for c in d.checks if not d.run_check(c, c.samples, coverage=True).passed]
    if failing:  # a check that fails on the record itself proves nothing on its mutants
        why = f"the record itself fails: {failing[0][:60]}"
        return [MutantOutcome(label, m.operator, "invalid", why) for m in mutants(d)]
    return [judge(d, mutant) for mutant in mutants(d)]


def mutation_report(
    labels: Iterable[str] | None = None,
    jobs: int | None = None,
    progress: Callable[[str], None] | None = None,
) -> list[MutantOutcome]:
    """Every mutant of every checked record (or of ``labels``), judged in ``jobs`` processes."""
    chosen = [lab for lab in (labels or chapter.labels()) if chapter[lab].checks]
    workers = jobs if jobs is not None else min(4, os.cpu_count() or 1)
    outcomes: list[MutantOutcome] = []
    if workers > 1 and len(chosen) > 1:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork")) as pool:
            for index, batch in enumerate(pool.map(_judge_label, chosen, chunksize=1), start=1):
                outcomes += batch
                if progress:
                    progress(f"{index}/{len(chosen)} records")
    else:
        for index, label in enumerate(chosen, start=1):
            outcomes += _judge_label(label)
            if progress:
                progress(f"{index}/{len(chosen)} records")
    return outcomes


def kill_table(outcomes: Sequence[MutantOutcome]) -> list[tuple[str, ...]]:
    """A row per record: mutants, killed/counted, equivalent and survived (which), conclusion kills."""
    rows = []
    for label in dict.fromkeys(o.label for o in outcomes):
        mine = [o for o in outcomes if o.label == label]
        killed = sum(o.status == "killed" for o in mine)
        equivalent = [o.operator for o in mine if o.status == "equivalent"]
        survived = [o.operator for o in mine if o.status in ("survived", "invalid")]
        counted = len(mine) - len(equivalent)
        rows.append(
            (
                label,
                str(len(mine)),
                f"{killed}/{counted}",
                ", ".join(equivalent) or "-",
                ", ".join(survived) or "-",
                str(sum(o.conclusion for o in mine)),
            )
        )
    return rows
