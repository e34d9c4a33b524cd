"""A derivation as a chain: every derived step follows from exactly what it names.

The rules a derivation obeys (each is checked here, each failure names the step and the rule):

1. **A derived step names its sources** (``Step.by``): earlier steps by number, other records by
   label. Only ``op="identity"`` (a standard identity of algebra or calculus, true on its own)
   names nothing.
2. **What it consumes is established by them.** Every ``using`` pair ``(old, new)`` is one of the
   named relations (either way round), or satisfies one of them (substituted, it reduces the named
   relation to an identity), or is notation (a symbol ``s`` for the function ``s(t)``). The
   ``solves`` equation and the ``ode`` are named relations, up to a nonzero factor.
3. **Each source is used**: it establishes a pair or the equation, or its left side occurs in the
   relation (and is replaced by its right side before the check), or the step is the source times
   a nonzero factor (a rearrangement), or, for a step that solves for an unknown or selects among
   branches (``op`` solve or combine), it is a fact about that unknown (an inequality, a limit, a
   value at a point) that backs the choice of the root.
4. **Nothing is left over**: every step but the last is used by a later step.
5. **Premises are the model, not the answer.** A premise names nothing, and (outside a definition)
   no premise states the record's result; a derivation that is no definition has a derived last
   step (checked with the conclusion, :func:`morphosym._derivation.concludes`).

With its sources' substitutions in place, the step is then verified as before
(:func:`morphosym._steps.verify_step`: symbolically, else numerically at 30 digits).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence

import sympy as sp

from ._steps import Step, StepCheck, normal_form, verify_step, zero_test
from .notation import one_line

#: a cited record's result by label (None: the registry lacks the label)
Cite = Callable[[str], "sp.Basic | None"]


def source_names(step: Step) -> str:
    """The sources of a step as a reader sees them: ``steps 2, 3 and (1.20)``."""
    numbers = [str(s) for s in step.by if isinstance(s, int)]
    labels = [f"({s})" for s in step.by if isinstance(s, str)]
    parts = []
    if numbers:
        parts.append(("step " if len(numbers) == 1 else "steps ") + ", ".join(numbers))
    parts.extend(labels)
    if len(parts) > 1:
        return ", ".join(parts[:-1]) + " and " + parts[-1]
    return parts[0] if parts else ""


def _notation(pair: tuple[sp.Basic, sp.Basic]) -> bool:
    """A symbol ``s`` for the value ``s(...)`` of the function of the same name, either way round."""
    old, new = pair
    applied = sp.core.function.AppliedUndef
    if isinstance(old, sp.Symbol) and isinstance(new, applied):
        return new.func.__name__ == old.name
    if isinstance(new, sp.Symbol) and isinstance(old, applied):
        return old.func.__name__ == new.name
    return False


def _vanishes(expr: sp.Basic) -> bool:
    try:
        return zero_test(expr)[0] != "failed"
    except Exception:  # an expression SymPy cannot evaluate here: not established
        return False


def _residual(relation: sp.Basic) -> sp.Basic | None:
    try:
        _, small, large = normal_form(relation)
        return large - small
    except (TypeError, ValueError):
        return None


def _apply(expr: sp.Basic, pairs: Sequence[tuple[sp.Basic, sp.Basic]]) -> sp.Basic:
    for old, new in pairs:
        expr = expr.subs(old, new)
    return expr


def _as_values(expr: sp.Basic, relation: sp.Basic) -> sp.Basic:
    """``alpha(t)`` read as the symbol ``alpha`` where ``relation`` names the value so (notation),
    for an expression free of derivatives and integrals (where the distinction matters)."""
    try:
        expr = sp.sympify(expr)
    except (sp.SympifyError, TypeError):
        return expr
    if not isinstance(expr, sp.Basic) or expr.has(sp.Derivative, sp.Integral):
        return expr
    names = {s.name: s for s in sp.sympify(relation).free_symbols if isinstance(s, sp.Symbol)}
    applied = {
        f: names[f.func.__name__]
        for f in sp.sympify(expr).atoms(sp.core.function.AppliedUndef)
        if f.func.__name__ in names
    }
    return expr.xreplace(applied) if applied else expr


def _establishes(pair: tuple[sp.Basic, sp.Basic], relation: sp.Basic, others: Sequence) -> bool:
    """Whether a named equation establishes the substitution ``old -> new`` (also read in the
    notation ``s`` for ``s(t)``)."""
    if not isinstance(relation, sp.Equality):
        return False
    others = [p for p in others if p is not pair]  # the step's other substitutions
    try:
        pair = (sp.sympify(pair[0]), sp.sympify(pair[1]))
    except (sp.SympifyError, TypeError):
        return False
    if _plain(pair, relation, others):
        return True
    read = (_as_values(pair[0], relation), _as_values(pair[1], relation))
    return read != tuple(pair) and _plain(read, relation, ())


def _states(pair: tuple[sp.Basic, sp.Basic], relation: sp.Basic) -> bool:
    """Whether ``relation`` is the equation ``old = new`` itself (either way round)."""
    return isinstance(relation, sp.Equality) and tuple(pair) in (
        (relation.lhs, relation.rhs),
        (relation.rhs, relation.lhs),
    )


def _plain(pair: tuple[sp.Basic, sp.Basic], relation: sp.Basic, others: Sequence) -> bool:
    old, new = pair
    lhs, rhs = relation.lhs, relation.rhs
    if (old, new) in ((lhs, rhs), (rhs, lhs)):
        return True
    try:
        if old == lhs and _vanishes(new - rhs):
            return True
        if old == rhs and _vanishes(new - lhs):
            return True
        if not relation.has(old):
            return False
        residual = (lhs - rhs).subs(old, new)
        if _vanishes(residual):
            return True
        return bool(others) and _vanishes(_apply(residual, others))
    except Exception:  # matrices against named matrices, say: no substitution established
        return False


def _proportional(first: sp.Basic, second: sp.Basic, pairs: Sequence) -> bool:
    """Whether ``first`` is ``second`` times a nonzero factor (positive for an inequality): the same
    relation rearranged, after the step's substitutions."""
    try:
        kind_first, kind_second = normal_form(first)[0], normal_form(second)[0]
    except TypeError:
        return False
    if kind_first != kind_second:
        return False
    a, b = _residual(first), _residual(second)
    if a is None or b is None:
        return False
    try:
        a, b = _apply(a, pairs), _apply(b, pairs)
        if isinstance(a, sp.MatrixBase) or isinstance(b, sp.MatrixBase):
            return isinstance(a, sp.MatrixBase) and isinstance(b, sp.MatrixBase) and _vanishes(a - b)
        if b == 0:
            return False
        ratio = sp.cancel(sp.together(a / b))
    except Exception:
        return False
    if kind_first == "=":
        return bool(ratio.is_nonzero) or (ratio.is_number and ratio != 0 and ratio.is_finite is not False)
    return bool(ratio.is_positive)


def _backs_a_choice(step: Step, source: sp.Basic, named: Sequence[sp.Basic]) -> bool:
    """Whether a named fact (an inequality, a limit, a value at a point) backs the step's choice of a
    root or branch: the step solves for an unknown (op solve) or selects among branches (op solve
    or combine), and the fact speaks of what is chosen: the unknown on the step's left side, or a
    quantity that one of its branch conditions tests, directly or through a named definition
    (``q = σ/µ`` among ``named``, where the conditions test σ/µ)."""
    if step.operation not in ("solve", "combine") or not isinstance(step.relation, sp.Equality):
        return False
    if isinstance(source, sp.Equality) and not source.has(sp.Limit, sp.Subs):
        return False
    chosen = _names(step.relation.lhs)
    tested: set[str] = set()
    for piecewise in sp.sympify(step.relation.rhs).atoms(sp.Piecewise):
        for _, condition in piecewise.args:
            if condition is not sp.true:
                tested |= _names(condition)
    for relation in named:  # a quantity defined from the tested ones is tested too
        if (
            isinstance(relation, sp.Equality)
            and isinstance(relation.lhs, sp.Symbol)
            and tested & _names(relation.rhs)
        ):
            tested.add(relation.lhs.name)
    return bool(_names(source) & (chosen | tested))


def _names(expr: sp.Basic) -> set[str]:
    """The names of the symbols and the undefined functions in ``expr``, bound ones included."""
    expr = sp.sympify(expr)
    names = {s.name for s in expr.atoms(sp.Symbol)}
    return names | {f.func.__name__ for f in expr.atoms(sp.core.function.AppliedUndef)}


def _equation_named(equation: sp.Basic, relation: sp.Basic, pairs: Sequence) -> bool:
    if equation == relation:
        return True
    return _proportional(equation, relation, pairs)


def _states_result(premise: sp.Basic, result: sp.Basic) -> bool:
    """Whether a premise says what the result says (the same relation, either way round, scaled)."""
    if premise == result:
        return True
    free = {getattr(s, "name", str(s)) for s in sp.sympify(premise).free_symbols}
    if free != {getattr(s, "name", str(s)) for s in sp.sympify(result).free_symbols}:
        return False
    return _proportional(premise, result, ())


def _sources(
    index: int, step: Step, steps: Sequence[Step], cite: Cite, own: str
) -> tuple[list[tuple[object, str, sp.Basic]], str]:
    """The named relations ``(key, name, relation)``, or why a name is not a source."""
    found = []
    for source in step.by:
        if isinstance(source, bool) or not isinstance(source, int | str):
            return [], f"names {source!r}: a source is a step number or a record's label"
        if isinstance(source, int):
            if not 1 <= source < index:
                before = f"steps 1–{index - 1}" if index > 2 else ("step 1" if index == 2 else "no step")
                return [], f"names step {source}, but only {before} come before it"
            found.append((source, f"step {source}", steps[source - 1].relation))
            continue
        if source == own:
            return [], f"cites its own record ({source})"
        relation = cite(source)
        if relation is None:
            return [], f"cites ({source}), which the registry does not hold"
        found.append((source, f"({source})", relation))
    return found, ""


#: a derived step's check, by the step, its place and what its sources say (a planted derivation
#: re-verifies only the steps whose sources it changed)
_MEMO: dict[tuple, tuple[StepCheck, frozenset[int]]] = {}


def check_step(
    index: int, step: Step, steps: Sequence[Step], cite: Cite, own: str = ""
) -> tuple[StepCheck, set[int]]:
    """Verify one derived step as following from what it names: its check, and the earlier steps it
    used (numbers)."""
    named = tuple(
        steps[s - 1].relation if isinstance(s, int) and not isinstance(s, bool) and 1 <= s < index else s
        for s in step.by
    )
    key = (index, step, named, own)
    if key not in _MEMO:
        check, used = _check_step(index, step, steps, cite, own)
        _MEMO[key] = (check, frozenset(used))
    check, used = _MEMO[key]
    return check, set(used)


def _check_step(
    index: int, step: Step, steps: Sequence[Step], cite: Cite, own: str = ""
) -> tuple[StepCheck, set[int]]:
    if step.op == "identity":
        if step.by or step.using or step.solves is not None or step.ode is not None:
            return StepCheck(
                index, "failed", "an identity is true on its own: it names and substitutes nothing"
            ), set()
        check = verify_step(index, step)
        if check.passed:
            check = dataclasses.replace(check, detail=f"a standard identity: {check.detail}")
        return check, set()
    if step.op == "arbitrary":
        return _check_arbitrary(index, step, steps, cite, own)
    if step.op == "localise":
        return _check_localise(index, step, steps, cite, own)
    if not step.by:
        return StepCheck(
            index,
            "failed",
            "names nothing it follows from: a derived step names the earlier steps, premises or "
            "records it rests on (by=...)",
        ), set()
    sources, problem = _sources(index, step, steps, cite, own)
    if problem:
        return StepCheck(index, "failed", problem), set()
    used: set[object] = set()
    for pair in step.using:
        if _notation(pair):
            continue
        # a source that states the pair itself first, then one that establishes it
        for key, _, relation in [s for s in sources if _states(pair, s[2])] + sources:
            if _establishes(pair, relation, step.using):
                used.add(key)
                break
        else:
            old, new = (sp.sstr(side) for side in pair)
            return StepCheck(
                index, "failed", f"substitutes {old} = {new}, which {source_names(step)} does not establish"
            ), set()
    for equation in [
        e for e in (step.solves, step.ode[0] if step.ode is not None else None) if e is not None
    ]:
        for key, _, relation in sources:
            if _equation_named(equation, relation, step.using):
                used.add(key)
                break
        else:
            return StepCheck(
                index, "failed", f"solves {sp.sstr(equation)}, which {source_names(step)} does not state"
            ), set()
    extra: list[tuple[sp.Basic, sp.Basic]] = []
    relation = _apply(step.relation, step.using) if step.using else step.relation
    rearranged = ""
    for key, name, source in sources:
        if key in used:
            continue
        if (
            isinstance(source, sp.Equality)
            and not isinstance(source.lhs, sp.MatrixBase)
            and (step.relation.has(source.lhs) or relation.has(source.lhs))
        ):
            extra.append((source.lhs, source.rhs))
            used.add(key)
        elif step.solves is None and step.ode is None and _proportional(step.relation, source, step.using):
            used.add(key)
            rearranged = name
        elif _backs_a_choice(step, source, [r for _, _, r in sources]):
            used.add(key)
    unused = [name for key, name, _ in sources if key not in used]
    if unused:
        return StepCheck(index, "failed", f"names {unused[0]} but uses nothing from it"), set()
    numbers = {key for key in used if isinstance(key, int)}
    if rearranged and not extra:
        return StepCheck(index, "symbolic", f"{rearranged} rearranged (times a nonzero factor)"), numbers
    # the named relations first (a source's left side in the step is replaced by its right side),
    # then the step's own substitutions
    # (and once more after them, where a source's left side appears only once they are made)
    check = None
    for pairs in ((*extra, *step.using, *extra), (*extra, *step.using)):
        try:
            check = verify_step(index, dataclasses.replace(step, using=pairs))
            break
        except Exception as error:  # SymPy cannot make a substitution (a bound variable, say)
            problem = f"the substitutions cannot be made: {type(error).__name__}: {error}"
    if check is None:
        return StepCheck(index, "failed", problem), set()
    if not check.passed and rearranged:
        return StepCheck(index, "symbolic", f"{rearranged} rearranged (times a nonzero factor)"), numbers
    return check, numbers


_INEQUALITIES = (sp.LessThan, sp.GreaterThan, sp.StrictLessThan, sp.StrictGreaterThan)


def _check_arbitrary(
    index: int, step: Step, steps: Sequence[Step], cite: Cite, own: str
) -> tuple[StepCheck, set[int]]:
    """``a + c·x ≤ 0`` for every real ``x`` (``step.every``), with ``a`` and ``c`` free of ``x``,
    gives ``c = 0``: the step names exactly one such inequality (and the equalities that define
    its terms), and states ``c = 0`` up to a nonzero constant factor."""
    x = step.every

    def failed(why: str) -> tuple[StepCheck, set[int]]:
        return StepCheck(index, "failed", why), set()

    if x is None or not isinstance(x, sp.Symbol):
        return failed("an arbitrary-variable step names the variable that takes every value (every=...)")
    if x.is_positive or x.is_nonnegative or x.is_negative or x.is_nonpositive or x.is_real is False:
        return failed(f"{one_line(x)} does not take every real value (its assumptions fix its sign)")
    if step.using or step.solves is not None or step.ode is not None:
        return failed("an arbitrary-variable step substitutes and solves nothing")
    if not isinstance(step.relation, sp.Equality):
        return failed("an arbitrary-variable step states that a coefficient vanishes: c = 0")
    sources, problem = _sources(index, step, steps, cite, own)
    if problem:
        return failed(problem)
    inequalities = [s for s in sources if isinstance(s[2], _INEQUALITIES)]
    if len(inequalities) != 1:
        return failed(f"names {len(inequalities)} inequalities: it rests on exactly one")
    key, name, inequality = inequalities[0]
    expr = inequality.lhs - inequality.rhs
    used = {key}
    for other_key, other_name, relation in sources:
        if other_key == key:
            continue
        if not isinstance(relation, sp.Equality) or not expr.has(relation.lhs):
            return failed(f"names {other_name} but uses nothing from it")
        expr = expr.subs(relation.lhs, relation.rhs)
        used.add(other_key)
    expr = sp.expand(sp.sympify(expr).doit())
    if not expr.has(x):
        return failed(f"{name} does not depend on {one_line(x)}")
    if not _vanishes(sp.diff(expr, x, 2)):
        return failed(f"{name} is not affine in {one_line(x)}: its coefficient is not fixed")
    coefficient = sp.diff(expr, x)
    claimed = sp.sympify(step.relation.lhs - step.relation.rhs).doit()
    if claimed.has(x) or claimed == 0:
        return failed(f"states {one_line(step.relation)}, not the coefficient of {one_line(x)} in {name}")
    ratio = sp.cancel(sp.together(claimed / coefficient))
    if not (ratio.is_number and ratio != 0 and ratio.is_finite):
        return failed(
            f"states {one_line(step.relation)}, not the coefficient of {one_line(x)} in {name} (= 0)"
        )
    numbers = {k for k in used if isinstance(k, int)}
    return StepCheck(
        index,
        "symbolic",
        f"{name} is affine in {one_line(x)}, which takes every value: its coefficient vanishes",
    ), numbers


def _check_localise(
    index: int, step: Step, steps: Sequence[Step], cite: Cite, own: str
) -> tuple[StepCheck, set[int]]:
    """``∫_Ω L dV ⋈ ∫_Ω R dV`` for every domain Ω, the integrands continuous, gives ``L ⋈ R`` at
    every point: the step names exactly one such relation, every term of which is an integral
    over the measure ``step.every``, and states the relation of the integrands (rearranged, times a
    positive factor for an inequality)."""
    measure = step.every

    def failed(why: str) -> tuple[StepCheck, set[int]]:
        return StepCheck(index, "failed", why), set()

    if measure is None or not isinstance(measure, sp.Symbol):
        return failed("a localisation names the measure of the arbitrary domain (every=dV)")
    if step.using or step.solves is not None or step.ode is not None:
        return failed("a localisation substitutes and solves nothing")
    sources, problem = _sources(index, step, steps, cite, own)
    if problem:
        return failed(problem)
    if len(sources) != 1:
        return failed(f"names {len(sources)} relations: a localisation rests on exactly one")
    key, name, relation = sources[0]
    try:
        kind, small, large = normal_form(relation)
        claimed = normal_form(step.relation)[0]
    except TypeError:
        return failed(f"{name} or the step is not a relation")
    if kind != claimed:
        return failed(f"{name} is a '{kind}' relation and the step a '{claimed}' one")
    terms = sp.Add.make_args(sp.expand(large - small))
    local = []
    for term in terms:
        factor, integrals = term.as_independent(sp.Integral, as_Add=False)
        if not (
            isinstance(integrals, sp.Integral)
            and integrals.limits == ((measure,),)
            and not factor.has(measure)
        ):
            return failed(f"{one_line(term)} in {name} is not an integral over {one_line(measure)}")
        local.append(factor * integrals.function)
    if sp.Add(*local).has(measure):
        return failed(f"an integrand of {name} depends on {one_line(measure)}")
    localised = {"=": sp.Eq, "<=": sp.Le, "<": sp.Lt}[kind](0, sp.Add(*local))
    if not _proportional(step.relation, localised, ()):
        return failed(f"states {one_line(step.relation)}, not {name} between its integrands")
    numbers = {key} if isinstance(key, int) else set()
    return StepCheck(
        index,
        "symbolic",
        f"{name} holds over every domain: its integrands obey it at every point (localisation)",
    ), numbers


def verify_chain(
    steps: Sequence[Step], result: sp.Basic, verdict: str, cite: Cite, own: str = ""
) -> tuple[StepCheck, ...]:
    """Every step's check under the rules of the module: premises stated (not the result), derived
    steps following from what they name, no step left unused."""
    checks: list[StepCheck] = []
    consumed: set[int] = set()
    for i, step in enumerate(steps, start=1):
        if step.premise:
            if step.by:
                checks.append(StepCheck(i, "failed", "a premise is stated, not derived: it names nothing"))
            elif verdict != "definition" and _states_result(step.relation, result):
                checks.append(
                    StepCheck(
                        i, "failed", "a premise may not state the result: the derivation must derive it"
                    )
                )
            else:
                checks.append(
                    StepCheck(
                        i, "premise", "an assumption, definition or modelling statement: stated, not derived"
                    )
                )
            continue
        check, numbers = check_step(i, step, steps, cite, own)
        consumed |= numbers
        checks.append(check)
    for i in range(1, len(steps)):
        if i not in consumed and checks[i - 1].passed:
            checks[i - 1] = StepCheck(i, "failed", "used by no later step: a derivation leaves nothing over")
    return tuple(checks)
