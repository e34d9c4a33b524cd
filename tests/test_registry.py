"""Every registered derivation: rendered, every step verified, every check passing, mutants caught."""

from __future__ import annotations

import dataclasses

import pytest
import sympy as sp

from morphosym import VERDICTS, chapter, to_latex, to_text
from morphosym.faces import _typeset

LABELS = chapter.labels()
CHECKED = [label for label in LABELS if chapter[label].checks]

# What issue 2 asks the registry to hold at least (equations and the running-text claims).
REQUIRED = {
    "1.1",
    "1.2",
    "1.2a",
    "1.2b",
    "1.3",
    "1.3a",
    "1.3b",
    "1.3c",
    "1.3d",
    "1.4",
    "1.5",
    "1.5a",
    "1.5b",
    "1.17",
    "1.18",
    "1.18a",
    "1.18b",
    "1.19",
    "1.19a",
    "1.20",
    "1.21",
    "1.21a",
    "1.21b",
    "1.21c",
    "1.21d",
}


# What issue 3 asks for: every equation of the tumour sections, 1.6-1.16 and 1.22-1.32.
TUMOUR = {f"1.{i}" for i in [*range(6, 17), *range(22, 33)]}


# What issue 4 asks for: every numbered equation of §1.3, 1.33-1.64.
THEORY = {f"1.{i}" for i in range(33, 65)}


def test_registry_holds_every_equation_of_the_3d_theory() -> None:
    assert set(LABELS) >= THEORY
    assert all(chapter[label].section.startswith("1.3.") for label in THEORY)
    assert all(chapter[label].note for label in THEORY), "every 3D-theory record carries a note"
    errata = {d.label for d in chapter if d.verdict == "erratum" and d.label in THEORY}
    assert {"1.43", "1.61", "1.64"} <= errata


def test_registry_holds_the_tumour_equations() -> None:
    assert set(LABELS) >= TUMOUR
    assert all(chapter[label].section in ("1.2.3", "1.2.5") for label in TUMOUR)
    definitions = {d.label for d in chapter if d.verdict == "definition"}
    assert {"1.6", "1.8", "1.15", "1.16", "1.22", "1.23"} <= definitions


def test_registry_holds_the_rod_results_in_chapter_order() -> None:
    assert REQUIRED <= set(LABELS)
    order = [d.label for d in chapter]
    assert order == list(chapter.labels())
    assert order[:6] == ["1.1", "1.2", "1.2a", "1.2b", "1.3", "1.3a"]
    assert order.index("1.5b") < order.index("1.17") < order.index("1.21") < order.index("1.21a")
    assert len(chapter) == len(LABELS)
    assert [d.label for d in chapter.section("1.2.4")][:2] == ["1.17", "1.18"]
    assert all(d.section.startswith("1.2") for d in chapter.section("1.2"))


@pytest.mark.parametrize("label", LABELS)
def test_record_is_well_formed(label: str) -> None:
    d = chapter[label]
    assert d.label == label
    assert d.verdict in VERDICTS
    assert d.title and d.section and d.steps
    assert isinstance(d.result, sp.core.relational.Relational)
    if d.verdict == "derived":
        assert d.printed is None and d.note, "a derived result says in its note what the chapter has"
    else:
        assert isinstance(d.printed, sp.core.relational.Relational)
    if d.verdict in ("erratum", "ambiguous"):
        assert d.note, "an erratum or ambiguity needs a note"
    if d.verdict != "definition":
        assert d.checks, "every result that is not a definition has an independent check"
        assert not d.steps[-1].premise or label == "1.43", "a derived result is not merely stated"
    with pytest.raises(dataclasses.FrozenInstanceError):
        d.label = "0.0"  # type: ignore[misc]


@pytest.mark.parametrize("label", LABELS)
def test_renders_to_latex_and_text(label: str) -> None:
    d = chapter[label]
    tex = to_latex(d, d.verify_steps())
    assert f"\\tag{{{label}}}" in tex
    assert _typeset.result_math(d)[0] in tex  # the result as the document prints it
    # an item per step, per assumption and per check (named, with its tolerance, where not run)
    items = len(d.steps) + len(d.assumptions) + len(d.checks)
    assert "\\begin{enumerate}" in tex and tex.count("\\item ") == items
    text = to_text(d)
    steps = text.split("Steps")[1].split("Result")[0]
    shown = [line for line in steps.splitlines() if not line.strip().startswith("[")]  # not the checks' words
    assert f"({label})" in text and "True" not in "\n".join(shown)  # no relation evaluated to True


@pytest.mark.parametrize("label", LABELS)
def test_every_step_verifies_and_the_last_is_the_result(label: str, outcomes) -> None:
    d, outcome = chapter[label], outcomes[label]
    assert len(outcome.steps) == len(d.steps)
    failed = [(c.index, c.detail) for c in outcome.steps if not c.passed]
    assert not failed
    assert any(c.status != "premise" for c in outcome.steps) or d.verdict == "definition"
    assert outcome.conclusion.passed, outcome.conclusion.detail


@pytest.mark.parametrize("label", LABELS)
def test_verdict_matches_the_printed_form(label: str, outcomes) -> None:
    d = chapter[label]
    assert outcomes[label].consistent
    if d.verdict in ("erratum", "derived"):
        assert not outcomes[label].agrees
    else:
        assert outcomes[label].agrees
    if d.verdict == "ambiguous":
        assert d.reading is not None


@pytest.mark.parametrize("label", CHECKED)
def test_default_checks_pass(label: str, outcomes) -> None:
    verification = outcomes[label].verification
    assert len(verification) == len(chapter[label].checks)
    assert verification.passed, [(r.method, r.max_rel_error, r.failure) for r in verification]


def test_the_verification_in_this_process_agrees_with_the_shared_one(outcomes) -> None:
    # a few records verified here again: the shared outcomes are this code's
    for label in ("1.2", "1.21a", "1.47"):
        d = chapter[label]
        assert [r.max_rel_error for r in d.check()] == [r.max_rel_error for r in outcomes[label].verification]
        assert d.verify_conclusion() == outcomes[label].conclusion


#: the tube's checks solve boundary-value problems at every draw: they run in the shared verification
#: (their default samples) and at many draws in the slow set, not at hypothesis draws by default
DRAWN = [label for label in CHECKED if not label.startswith("T.")]


@pytest.mark.parametrize("label", DRAWN)
def test_checks_at_drawn_parameters(label: str) -> None:
    """Every check of every record at a few hypothesis-drawn parameter sets of its own space."""
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from ._helpers import DEFAULT_EXAMPLES, run_check, space_strategy

    @settings(max_examples=DEFAULT_EXAMPLES)
    @given(data=st.data())
    def run(data: st.DataObject) -> None:
        for index, check in enumerate(chapter[label].checks):
            run_check(label, index, data.draw(space_strategy(check.space), label=check.method))

    run()


@pytest.mark.slow
@pytest.mark.parametrize("label", CHECKED)
def test_checks_at_many_drawn_parameters(label: str) -> None:
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from ._helpers import run_check, space_strategy

    @settings(max_examples=25)
    @given(data=st.data())
    def run(data: st.DataObject) -> None:
        for index, check in enumerate(chapter[label].checks):
            run_check(label, index, data.draw(space_strategy(check.space), label=check.method))

    run()


def test_chapter_iterates_records_and_looks_up_by_label_or_record() -> None:
    first = next(iter(chapter))
    assert first.label == "1.1" and chapter[first] is first and first in chapter and "1.1" in chapter
    assert dict(chapter.items())["1.21"] is chapter["1.21"]
    assert chapter.get("9.99") is None
    assert repr(chapter["1.21"]) == "Derivation('1.21', '" + chapter["1.21"].title + "', verdict='erratum')"


def _printed_mutants(d) -> dict[str, object]:
    """The print changed three ways: its right side by 1e-3, its right side to 0, its left side doubled."""
    base = d.reading if d.verdict == "ambiguous" else d.printed
    out = {
        "rhs-x1.001": base.func(base.lhs, base.rhs * sp.Rational(1001, 1000), evaluate=False),
        "rhs-0": base.func(base.lhs, 0, evaluate=False),
        "lhs-x2": base.func(2 * base.lhs, base.rhs, evaluate=False),
    }
    return {name: m for name, m in out.items() if m != base}


def _agreeing_prints() -> list[str]:
    return [
        d.label
        for d in chapter
        if d.printed is not None
        and d.verdict in ("agrees", "ambiguous", "definition")
        and isinstance(d.printed, sp.core.relational.Relational)
        and not isinstance(d.printed.rhs, sp.MatrixBase)
    ]


#: the review's cases: comparisons that ignored the printed left side, or agreed with a right side of 0
REVIEWED_PRINTS = ["1.3d", "1.14a", "1.16b", "1.19a", "1.21d", "1.39", "1.50a", "1.37", "1.40"]


def _assert_a_changed_print_changes_the_verdict(label: str) -> None:
    d = chapter[label]
    field = "reading" if d.verdict == "ambiguous" else "printed"
    assert d.agrees_with_printed()
    agreeing = [
        name
        for name, mutant in _printed_mutants(d).items()
        if dataclasses.replace(d, **{field: mutant}).agrees_with_printed()
    ]
    assert agreeing == [], f"{label}: the changed print still agrees ({', '.join(agreeing)})"


@pytest.mark.parametrize("label", REVIEWED_PRINTS)
def test_a_changed_print_changes_the_verdict(label: str) -> None:
    _assert_a_changed_print_changes_the_verdict(label)


@pytest.mark.slow
@pytest.mark.parametrize("label", _agreeing_prints())
def test_a_changed_print_changes_the_verdict_everywhere(label: str) -> None:
    _assert_a_changed_print_changes_the_verdict(label)
