"""A derivation is a chain: each derived step follows from exactly what it names (issue 21).

The rules of :mod:`morphosym._chain`, each tried on a small derivation built here, then on the
registry: every record's steps name their sources, and the plantings of :mod:`morphosym._planted`
(an adversary's faked proofs) are caught by the steps or the conclusion.
"""

from __future__ import annotations

import dataclasses

import pytest
import sympy as sp

from morphosym import Step, chapter
from morphosym._chain import source_names, verify_chain
from morphosym._planted import PLANTINGS, planted_report, planted_table, plantings

a, b, x = sp.symbols("a b x", positive=True)
y = sp.Symbol("y", positive=True)
t = sp.Symbol("t", real=True)

RESULT = sp.Eq(y, 2 * a + 2)
#: a good chain: two premises, a substitution, a simplification
GOOD = (
    Step(sp.Eq(y, 2 * x), "the model", premise=True),
    Step(sp.Eq(x, a + 1), "the constraint", premise=True),
    Step(sp.Eq(y, 2 * (a + 1)), "substitute the constraint", using=((x, a + 1),), by=(1, 2)),
    Step(RESULT, "expand", by=(3,)),
)


def _cite(label: str):
    return sp.Eq(x, a + 1) if label == "9.9" else None


def _checks(steps, result=RESULT, verdict="derived"):
    return verify_chain(steps, result, verdict, _cite, own="9.1")


def _failed(steps, **kw) -> dict[int, str]:
    return {c.index: c.detail for c in _checks(steps, **kw) if not c.passed}


def test_a_good_chain_passes() -> None:
    assert _failed(GOOD) == {}


def test_a_derived_step_must_name_what_it_follows_from() -> None:
    steps = list(GOOD)
    steps[3] = dataclasses.replace(GOOD[3], by=())
    assert "names nothing it follows from" in _failed(steps)[4]


def test_an_identity_names_nothing_and_holds_on_its_own() -> None:
    lemma = Step(
        sp.Eq(
            sp.Derivative(1 / sp.Function("g")(t), t),
            -sp.Derivative(sp.Function("g")(t), t) / sp.Function("g")(t) ** 2,
        ),
        "chain rule",
        op="identity",
    )
    checks = verify_chain((lemma,), lemma.relation, "derived", _cite)
    assert checks[0].passed and "standard identity" in checks[0].detail
    named = dataclasses.replace(lemma, by=(1,))
    assert not verify_chain((lemma, named), lemma.relation, "derived", _cite)[1].passed


def test_a_substitution_must_be_established_by_a_named_source() -> None:
    steps = list(GOOD)
    steps[2] = dataclasses.replace(GOOD[2], by=(1,))  # the constraint x = a + 1 is not named
    assert "does not establish" in _failed(steps)[3]
    lying = dataclasses.replace(GOOD[2], using=((x, a + 2),), relation=sp.Eq(y, 2 * (a + 2)))
    assert "does not establish" in _failed([*GOOD[:2], lying, GOOD[3]])[3]


def test_a_substitution_may_satisfy_a_named_equation() -> None:
    g = sp.Symbol("gamma", positive=True)
    steps = (
        Step(sp.Eq(y, g), "law", premise=True),
        Step(sp.Eq(a * g, 1), "constraint", premise=True),
        Step(sp.Eq(y, 1 / a), "solve the constraint for gamma", using=((g, 1 / a),), by=(1, 2)),
    )
    assert _failed(steps, result=sp.Eq(y, 1 / a)) == {}


def test_a_cited_record_is_a_source_and_an_unknown_one_is_refused() -> None:
    steps = list(GOOD)
    steps[1:3] = [dataclasses.replace(GOOD[2], by=(1, "9.9"))]
    steps[2:] = [dataclasses.replace(GOOD[3], by=(2,))]
    assert _failed(steps) == {}
    steps[1] = dataclasses.replace(steps[1], by=(1, "9.8"))
    assert "registry does not hold" in _failed(steps)[2]
    steps[1] = dataclasses.replace(steps[1], by=(1, "9.1"))
    assert "its own record" in _failed(steps)[2]


def test_a_source_must_come_before_and_be_used() -> None:
    steps = list(GOOD)
    steps[2] = dataclasses.replace(GOOD[2], by=(1, 2, 4))
    assert "only steps 1–2 come before it" in _failed(steps)[3]
    unrelated = Step(sp.Eq(b, 3), "an unrelated premise", premise=True)
    steps = [*GOOD[:3], unrelated, dataclasses.replace(GOOD[3], by=(3, 4))]
    assert "uses nothing from it" in _failed(steps)[5]


def test_nothing_is_left_over() -> None:
    unused = Step(sp.Eq(b, 3), "a premise no step uses", premise=True)
    steps = [unused, *GOOD]
    steps = [steps[0], *(dataclasses.replace(s, by=tuple(k + 1 for k in s.by)) for s in steps[1:])]
    assert "used by no later step" in _failed(steps)[1]


def test_a_premise_is_the_model_not_the_answer() -> None:
    stated = (Step(RESULT, "the result, stated", premise=True),)
    assert "may not state the result" in _failed(stated)[1]
    scaled = (Step(sp.Eq(2 * y, 4 * a + 4), "the result, doubled", premise=True),)
    assert "may not state the result" in _failed(scaled)[1]
    assert _checks(stated, verdict="definition")[0].passed  # a definition states its relation
    premise_naming = dataclasses.replace(GOOD[1], by=(1,))
    assert "names nothing" in _failed([GOOD[0], premise_naming, *GOOD[2:]])[2]


def test_a_solved_equation_must_be_named() -> None:
    steps = (
        Step(sp.Eq(y, a * x), "the law", premise=True),
        Step(sp.Eq(y, 2), "the condition", premise=True),
        Step(sp.Eq(a * x, 2), "the condition in the law", using=((y, a * x),), by=(1, 2)),
        Step(sp.Eq(x, 2 / a), "solve for x", solves=sp.Eq(a * x, 2), by=(3,)),
    )
    assert _failed(steps, result=sp.Eq(x, 2 / a)) == {}
    other = dataclasses.replace(steps[3], solves=sp.Eq(a * x, 3), relation=sp.Eq(x, 3 / a))
    assert "does not state" in _failed((*steps[:3], other), result=sp.Eq(x, 3 / a))[4]


def test_a_premise_equivalent_to_the_result_is_refused() -> None:
    # solving the one premise for the unknown derives nothing: the premise already says the result
    steps = (
        Step(sp.Eq(a * x - 2, 0), "the equation", premise=True),
        Step(sp.Eq(x, 2 / a), "solve for x", solves=sp.Eq(a * x - 2, 0), by=(1,)),
    )
    assert "may not state the result" in _failed(steps, result=sp.Eq(x, 2 / a))[1]


def test_a_record_ending_on_a_premise_is_refused_unless_a_definition() -> None:
    record = chapter["1.21a"]
    faked = dataclasses.replace(record, steps=(Step(record.result, "stated", premise=True),))
    assert not faked.verify_conclusion().passed
    assert "premise" in faked.verify_conclusion().detail


def test_source_names_read_as_prose() -> None:
    assert source_names(GOOD[2]) == "steps 1, 2"
    assert source_names(Step(RESULT, "r", by=(3, "1.20"))) == "step 3 and (1.20)"


# ----------------------------------------------------------------------------------- the registry
def test_every_derived_step_of_the_registry_names_its_sources_and_its_operation() -> None:
    unnamed = [
        (d.label, i)
        for d in chapter
        for i, s in enumerate(d.steps, start=1)
        if not s.premise and not s.by and s.operation != "identity"
    ]
    assert unnamed == []


def test_every_record_is_a_chain(outcomes) -> None:
    # the shared verification (conftest.outcomes) holds every record's chain checks and conclusion
    broken = {
        label: [(c.index, c.detail[:80]) for c in o.steps if not c.passed]
        for label, o in outcomes.items()
        if not all(c.passed for c in o.steps) or not o.conclusion.passed
    }
    assert broken == {} and set(outcomes) == set(chapter.labels())


def test_the_shared_chain_checks_are_this_code_s(outcomes) -> None:
    for label in ("1.21", "1.60", "T.5"):
        assert chapter[label].verify_steps() == outcomes[label].steps


SAMPLE = ("1.2", "1.21", "1.31", "1.12", "1.47", "1.57")


def test_plantings_of_a_sample_are_caught_by_the_steps_or_the_conclusion() -> None:
    # the whole registry: in the slow set, and in CI through morphosym verify --mutants
    outcomes = planted_report(SAMPLE, jobs=1)
    assert {o.operator for o in outcomes} == set(PLANTINGS)
    assert [o for o in outcomes if o.status not in ("caught", "equivalent")] == []
    rows = planted_table(outcomes)
    assert [row[0] for row in rows] == list(PLANTINGS)


def test_a_planting_that_the_steps_miss_is_reported_as_survived(monkeypatch) -> None:
    """Mutate the checker: with the chain rules off (steps checked on their own, as before issue
    21), the plantings survive, and the report says so."""
    from morphosym import _derivation, _steps

    def alone(steps, result, verdict, cite, own=""):
        return tuple(_steps.verify_step(i, s) for i, s in enumerate(steps, start=1))

    monkeypatch.setattr(_derivation, "verify_chain", alone)
    record = chapter["1.21"]
    survivors = [p for p in plantings(record) if p.operator == "step-identity"]
    from morphosym._planted import judge

    assert any(judge(record, p).status == "survived" for p in survivors)


@pytest.mark.slow
def test_every_planting_of_every_record_is_caught() -> None:
    # one step-identity planting per record (its middle step) keeps CI's slow set in time; every
    # step is planted by morphosym verify --mutants (the README's table)
    outcomes = planted_report(jobs=2, every_step=False)
    assert [(o.label, o.operator, o.why) for o in outcomes if o.status not in ("caught", "equivalent")] == []


def test_the_faces_show_where_each_step_comes_from() -> None:
    from morphosym.faces import myst, tex, text

    d = chapter["1.21"]
    shown = [text.to_text(d), tex.to_latex(d), myst.to_markdown(d)]
    for written in shown:
        assert "stated: a premise" in written and "by substitution" in written


@pytest.mark.parametrize("label", ["1.2b", "1.21a"])
def test_a_last_step_on_the_wrong_cardano_root_is_caught_by_the_conclusion(label: str) -> None:
    """The cubic's other real root, cos((θ − 2π)/3) for cos(θ/3), satisfies the same cubic: only a
    conclusion that samples every branch of the result sees it (the review found it accepted)."""
    d = chapter[label]
    last = d.steps[-1]
    (cosine,) = [c for c in last.relation.rhs.atoms(sp.cos) if c.args[0].has(sp.acos)]
    theta = 3 * cosine.args[0]
    wrong_root = sp.cos((theta - 2 * sp.pi) / 3)
    planted = dataclasses.replace(
        last,
        relation=sp.Eq(last.relation.lhs, last.relation.rhs.xreplace({cosine: wrong_root}), evaluate=False),
    )
    assert planted.relation != last.relation
    faked = dataclasses.replace(d, steps=(*d.steps[:-1], planted))
    assert d.verify_conclusion().passed
    assert not faked.verify_conclusion().passed


def test_an_arbitrary_rate_makes_its_coefficient_vanish() -> None:
    """Coleman–Noll's argument as a rule: a + c·r ≤ 0 for every real r gives c = 0, and nothing
    else: a wrong coefficient, a variable of fixed sign, a term in r², no inequality are refused."""
    r = sp.Symbol("r", real=True)
    c, d = sp.symbols("c d", real=True)
    lam = sp.Symbol("Lambda", real=True)
    base = (
        Step(sp.Le(lam, d), "the inequality, for every process", premise=True),
        Step(sp.Eq(lam, a + (c + y) * r), "Λ, affine in the rate r", premise=True),
    )
    good = Step(sp.Eq(c + y, 0), "r is arbitrary", by=(1, 2), op="arbitrary", every=r)
    result = sp.Eq(c + y, 0)

    def detail(step, steps=base, relation=result):
        return verify_chain((*steps, step), relation, "derived", _cite)[-1]

    assert detail(good).passed and "every value" in detail(good).detail
    assert detail(dataclasses.replace(good, relation=sp.Eq(-3 * c - 3 * y, 0))).passed  # a nonzero factor
    assert not detail(dataclasses.replace(good, relation=sp.Eq(c - y, 0))).passed
    assert not detail(dataclasses.replace(good, relation=sp.Eq(a, 0))).passed
    positive = sp.Symbol("r", positive=True)
    assert "does not take every real value" in detail(dataclasses.replace(good, every=positive)).detail
    assert "names" in detail(dataclasses.replace(good, every=None)).detail
    squared = (base[0], Step(sp.Eq(lam, a + (c + y) * r + r**2), "Λ with r²", premise=True))
    assert "not affine" in detail(good, steps=squared).detail
    equalities = (Step(sp.Eq(lam, d), "an equality", premise=True), base[1])
    assert "inequalities" in detail(good, steps=equalities).detail
    assert "uses nothing" in detail(dataclasses.replace(good, by=(1, 2, "9.9"))).detail


def test_coleman_noll_s_argument_is_checked_not_stated() -> None:
    d = chapter["1.60"]
    assert not any(s.premise for s in d.steps)
    assert d.steps[0].operation == "arbitrary" and all(c.status == "symbolic" for c in d.verify_steps())


def test_a_fact_backs_a_root_only_where_it_speaks_of_the_unknown() -> None:
    """A named inequality counts as used by a solve step only when it speaks of what is chosen:
    the unknown, or a quantity a branch condition tests; a side fact kept alive by naming it there
    is refused (it was accepted while the rule asked only for a shared symbol anywhere)."""
    z = sp.Symbol("z", real=True)
    square = Step(sp.Eq(z**2, a), "the model", premise=True)
    root = Step(sp.Eq(z, sp.sqrt(a)), "the positive root", solves=sp.Eq(z**2, a), by=(1, 2), op="solve")
    backed = (square, Step(z > 0, "z is a length", premise=True), root)
    assert _failed(backed, result=root.relation) == {}
    side = (square, Step(a > 1, "a fact of the data, not of the root", premise=True), root)
    assert "uses nothing" in _failed(side, result=root.relation)[3]


def test_a_relation_over_every_domain_localises_to_its_integrands() -> None:
    """Localisation as a rule: ∫ L dV ≥ ∫ R dV over every domain gives L ≥ R; a term outside the
    integrals, a reversed or rescaled integrand, an integrand in dV are refused (the solve step that
    did this before checked only that the integrands' relation implies the integrals')."""
    dv = sp.Symbol("dV", positive=True)
    f, g = sp.symbols("f g", real=True)
    source = Step(sp.Ge(sp.Integral(f, dv), sp.Integral(g, dv)), "for every domain", premise=True)
    good = Step(sp.Ge(f, g), "localise", by=(1,), op="localise", every=dv)

    def check(step, first=source):
        return verify_chain((first, step), step.relation, "derived", _cite)[-1]

    assert check(good).passed and "localisation" in check(good).detail
    assert check(dataclasses.replace(good, relation=sp.Ge(2 * f, 2 * g))).passed  # a positive factor
    assert not check(dataclasses.replace(good, relation=sp.Le(f, g))).passed
    assert not check(dataclasses.replace(good, relation=sp.Ge(f, 2 * g))).passed
    assert "names the measure" in check(dataclasses.replace(good, every=None)).detail
    loose = Step(sp.Ge(sp.Integral(f, dv), g), "a term outside the integral", premise=True)
    assert "is not an integral" in check(good, first=loose).detail
    inside = Step(sp.Ge(sp.Integral(f * dv, dv), sp.Integral(g, dv)), "an integrand in dV", premise=True)
    assert not check(good, first=inside).passed


def test_the_balance_laws_localise_by_the_rule() -> None:
    kinds = {chapter[label].steps[i].operation for label, i in (("1.41", 2), ("1.44", 2), ("1.46", 7))}
    assert kinds == {"localise"} and not any(
        s.premise and "localisation" in s.reason for s in chapter["1.46"].steps
    )
