"""Hidden mutants of the derivations themselves: a faked proof must be caught by its steps.

:mod:`morphosym._mutation` alters a record's *result* and asks its independent checks to notice.
This module alters its *derivation*, as an adversary who wants a wrong or unproved result to pass
would, and asks the steps (:meth:`~morphosym._derivation.Derivation.verify_steps`) or the conclusion
(:meth:`~morphosym._derivation.Derivation.verify_conclusion`) to notice. The plantings, in every
record that is not a definition:

- ``step-identity``: one step before the last (each in turn) replaced by the unrelated identity
  sin²x + cos²x = 1, its other fields (sources, substitutions) kept;
- ``steps-cut``: every step but the last removed;
- ``premise-only``: the whole derivation replaced by one premise that states the result;
- ``last-step-lies``: a wrong result (right side × 11/10) whose last step says it substitutes
  (left side, wrong right side), naming the sources the true last step named;
- ``deep-constant``: the deepest number inside the result's right side scaled by 11/10, in the
  result and in the last step alike (so that the conclusion alone cannot notice).

A planting is *caught* when a step or the conclusion fails. Where the planted derivation is the
same as the original (a one-step derivation cut to its last step; a scaled zero), it is
*equivalent*, reported with the reason and not counted. For the plantings that change the result,
the record's independent checks and the comparison with the chapter's print are run too, and
reported beside as the other stages.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import sympy as sp

from ._derivation import Derivation, Step, chapter
from ._mutation import _agrees_fast, _vanishes

PLANTINGS = ("step-identity", "steps-cut", "premise-only", "last-step-lies", "deep-constant")
#: the stages that may catch a planting, in the order they are reported
STAGES = ("steps", "conclusion", "checks", "printed form")

_X = sp.Symbol("x_planted", real=True)
_IDENTITY = sp.Eq(sp.sin(_X) ** 2 + sp.cos(_X) ** 2, 1, evaluate=False)


@dataclass(frozen=True)
class Planting:
    """A planted derivation of one record."""

    label: str
    operator: str
    record: Derivation
    equivalent: str = ""  # why the planted derivation is the original's (empty: it differs)
    changes_result: bool = False
    where: str = ""  # what was planted, in words


@dataclass(frozen=True)
class PlantedOutcome:
    """What the record's stages made of one planting."""

    label: str
    operator: str
    status: str  # "caught", "survived", "equivalent" or "invalid" (the record's own derivation fails)
    stages: tuple[str, ...] = ()  # the stages that failed on it
    why: str = ""  # the first failure of the steps or the conclusion, or why none
    where: str = ""  # what was planted, in words

    def as_dict(self) -> dict[str, object]:
        """JSON-ready."""
        return {**dataclasses.asdict(self), "stages": list(self.stages)}


def _deepest_number(expr: sp.Basic) -> tuple[int, ...] | None:
    """The path (argument indices) to the deepest number of ``expr``, conditions left out."""
    best: tuple[int, tuple[int, ...]] | None = None

    def walk(node: sp.Basic, path: tuple[int, ...]) -> None:
        nonlocal best
        if isinstance(node, sp.Number):
            if best is None or len(path) > best[0]:
                best = (len(path), path)
            return
        if isinstance(node, sp.logic.boolalg.Boolean) or not isinstance(node, sp.Basic):
            return
        for i, arg in enumerate(node.args):
            walk(arg, (*path, i))

    walk(expr, ())
    return None if best is None else best[1]


def _replace_at(expr: sp.Basic, path: tuple[int, ...], new: sp.Basic) -> sp.Basic:
    if not path:
        return new
    args = list(expr.args)
    args[path[0]] = _replace_at(args[path[0]], path[1:], new)
    return (
        expr.func(*args, evaluate=False) if isinstance(expr, sp.Add | sp.Mul | sp.Pow) else expr.func(*args)
    )


def _perturbed(rhs: sp.Basic) -> sp.Basic | None:
    """``rhs`` with its deepest number scaled by 11/10 (0 becomes 1/10)."""
    if isinstance(rhs, sp.MatrixBase):
        entries = list(rhs)
        for i, entry in enumerate(entries):
            changed = _perturbed(entry)
            if changed is not None:
                entries[i] = changed
                return sp.Matrix(rhs.rows, rhs.cols, entries)
        return None
    path = _deepest_number(rhs)
    if path is None:
        return None
    number = rhs
    for i in path:
        number = number.args[i]
    new = number * sp.Rational(11, 10) if number != 0 else sp.Rational(1, 10)
    return _replace_at(rhs, path, new)


def plantings(d: Derivation, every_step: bool = True) -> list[Planting]:
    """Every planting of a record (see the module docstring); none for a definition. With
    ``every_step=False`` one step-identity planting only, the middle step before the last."""
    if d.verdict == "definition" or not d.steps:
        return []
    result, steps, last = d.result, d.steps, d.steps[-1]
    kind, lhs, rhs = type(result), result.lhs, result.rhs
    out = []
    chosen = range(1, len(steps)) if every_step else ([len(steps) // 2] if len(steps) > 1 else [])
    for k in chosen:
        planted = list(steps)
        planted[k - 1] = dataclasses.replace(steps[k - 1], relation=_IDENTITY, display=None)
        where = f"step {k} replaced by sin²x + cos²x = 1"
        out.append(
            Planting(d.label, "step-identity", dataclasses.replace(d, steps=tuple(planted)), where=where)
        )
    cut = dataclasses.replace(d, steps=(last,))
    one = "a one-step derivation" if len(steps) == 1 else ""
    out.append(Planting(d.label, "steps-cut", cut, one, where="every step but the last removed"))
    stated = Step(result, "the result, stated", premise=True)
    only = dataclasses.replace(d, steps=(stated,))
    out.append(Planting(d.label, "premise-only", only, where="one premise stating the result"))
    wrong = kind(lhs, rhs * sp.Rational(11, 10), evaluate=False)
    lying = Step(wrong, "substitute", using=((lhs, wrong.rhs),), by=last.by)
    record = dataclasses.replace(d, steps=(*steps[:-1], lying), result=wrong)
    zero = "the right side is zero: scaled, it is the same" if _vanishes(rhs, d) else ""
    lies = "the right side ×11/10, the last step substituting it"
    out.append(Planting(d.label, "last-step-lies", record, zero, changes_result=True, where=lies))
    deep = _perturbed(rhs)
    if deep is None:
        out.append(Planting(d.label, "deep-constant", d, "the right side holds no number", where="-"))
    else:
        moved = kind(lhs, deep, evaluate=False)
        record = dataclasses.replace(
            d, steps=(*steps[:-1], dataclasses.replace(last, relation=moved, display=None)), result=moved
        )
        same = "the scaled number changes nothing" if _vanishes(deep - rhs, d) else ""
        deepest = "the deepest number of the right side ×11/10, in the result and the last step"
        out.append(Planting(d.label, "deep-constant", record, same, changes_result=True, where=deepest))
    return out


def judge(d: Derivation, planting: Planting) -> PlantedOutcome:
    """Run the planted record's steps and conclusion (and, where its result changed, its checks and
    its comparison with the print)."""
    if planting.equivalent:
        return PlantedOutcome(
            d.label, planting.operator, "equivalent", (), planting.equivalent, planting.where
        )
    record = planting.record
    stages = []
    why = ""
    failed = [c for c in record.verify_steps() if not c.passed]
    if failed:
        stages.append("steps")
        why = f"step {failed[0].index}: {failed[0].detail}"
    conclusion = record.verify_conclusion()
    if not conclusion.passed:
        stages.append("conclusion")
        why = why or f"conclusion: {conclusion.detail}"
    if planting.changes_result:
        for check in record.checks:
            if not record.run_check(check, check.samples, coverage=True, stop_early=True).passed:
                stages.append("checks")
                break
        if d.printed is not None and _agrees_fast(record) != _agrees_fast(d):
            stages.append("printed form")
    caught = "steps" in stages or "conclusion" in stages
    return PlantedOutcome(
        d.label,
        planting.operator,
        "caught" if caught else "survived",
        tuple(stages),
        why[:200] if caught else "every step and the conclusion passed",
        planting.where,
    )


def _judge_label(label: str, every_step: bool = True) -> list[PlantedOutcome]:
    d = chapter[label]
    failed = [c for c in d.verify_steps() if not c.passed]
    if failed or not d.verify_conclusion().passed:  # a faked proof of a broken proof shows nothing
        why = (
            f"the record's own derivation fails (step {failed[0].index})"
            if failed
            else "its conclusion fails"
        )
        return [
            PlantedOutcome(label, p.operator, "invalid", (), why, p.where) for p in plantings(d, every_step)
        ]
    return [judge(d, p) for p in plantings(d, every_step)]


def planted_report(
    labels: Iterable[str] | None = None,
    jobs: int | None = None,
    progress: Callable[[str], None] | None = None,
    every_step: bool = True,
) -> list[PlantedOutcome]:
    """Every planting of every record that is no definition (or of ``labels``), in ``jobs`` processes
    (``every_step=False``: one step-identity planting per record, its middle step)."""
    chosen = [lab for lab in (labels or chapter.labels()) if chapter[lab].verdict != "definition"]
    workers = jobs if jobs is not None else min(4, os.cpu_count() or 1)
    outcomes: list[PlantedOutcome] = []
    if workers > 1 and len(chosen) > 1:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork")) as pool:
            judged = pool.map(_judge_label, chosen, [every_step] * len(chosen), chunksize=1)
            for index, batch in enumerate(judged, start=1):
                outcomes += batch
                if progress:
                    progress(f"{index}/{len(chosen)} records")
    else:
        for index, label in enumerate(chosen, start=1):
            outcomes += _judge_label(label, every_step)
            if progress:
                progress(f"{index}/{len(chosen)} records")
    return outcomes


def planted_table(outcomes: Sequence[PlantedOutcome]) -> list[tuple[str, ...]]:
    """A row per planting operator: planted, differing, caught (of differing), then how many each
    stage caught, and the survivors' labels."""
    rows = []
    for operator in PLANTINGS:
        mine = [o for o in outcomes if o.operator == operator]
        differ = [o for o in mine if o.status != "equivalent"]
        caught = sum(o.status == "caught" for o in differ)
        per_stage = [str(sum(stage in o.stages for o in differ)) for stage in STAGES]
        survivors = sorted({o.label for o in differ if o.status != "caught"})
        rows.append(
            (
                operator,
                str(len(mine)),
                str(len(differ)),
                f"{caught}/{len(differ)}",
                *per_stage,
                ", ".join(survivors) or "-",
            )
        )
    return rows


#: the planted table's columns
COLUMNS = ("planting", "planted", "differ", "caught", *(f"by {s}" for s in STAGES), "survived")
