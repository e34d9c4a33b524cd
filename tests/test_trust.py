"""Checks that cannot be fooled: each item of the trust review, reproduced and required to fail.

A reversed inequality, a doubled left side, one altered branch of a Piecewise, a perturbation just
above a 30-digit tolerance, a result that does not follow from its steps, a check call that runs
nothing: every one must now be caught by the record's own machinery.
"""

from __future__ import annotations

import dataclasses

import mpmath
import pytest
import sympy as sp

from morphosym import chapter
from morphosym._checks import Check, Slack, relative_error
from morphosym._derivation import same_relation
from morphosym._mutation import kill_table, mutants, mutation_report

_FLIP = {
    sp.LessThan: sp.GreaterThan,
    sp.GreaterThan: sp.LessThan,
    sp.StrictLessThan: sp.StrictGreaterThan,
    sp.StrictGreaterThan: sp.StrictLessThan,
}


def _with(label: str, result: sp.Basic):
    return dataclasses.replace(chapter[label], result=result)


def _fails(derivation) -> bool:
    return not derivation.check().passed


INEQUALITIES = ["1.46", "1.47", "1.53", "1.57", "1.61", "1.62"]


@pytest.mark.parametrize("label", INEQUALITIES)
def test_a_reversed_inequality_fails_its_check_its_steps_and_the_print(label: str) -> None:
    d = chapter[label]
    reversed_ = _FLIP[type(d.result)](d.result.lhs, d.result.rhs, evaluate=False)
    altered = _with(label, reversed_)
    assert d.check().passed
    assert _fails(altered), "the reversed inequality passed its check"
    assert not altered.verify_conclusion().passed, "the reversed inequality follows from the steps"
    assert not same_relation(reversed_, d.printed, d.parameters), "it agrees with the print"


@pytest.mark.parametrize("label", ["1.10", "1.18a", "1.19a", "1.31", "1.32", "1.41", "1.44", "1.47", "1.53"])
def test_a_doubled_left_side_fails_its_check(label: str) -> None:
    d = chapter[label]
    doubled = type(d.result)(2 * d.result.lhs, d.result.rhs, evaluate=False)
    assert _fails(_with(label, doubled))


def test_every_branch_is_sampled_and_judged() -> None:
    # the example: the hyperbolic branch of 1.50a doubled (3.47 instead of 1.73 at σ* = −1.4 µ)
    d = chapter["1.50a"]
    pieces = sp.piecewise_fold(d.result.rhs).args
    doubled = sp.Piecewise(*[(2 * e if i == 0 else e, c) for i, (e, c) in enumerate(pieces)])
    assert float(d.twin(**{"lambda": 1.0}, sigma_star=-1.4, mu=1.0)) == pytest.approx(1 / 0.578, rel=0.01)
    assert _fails(_with("1.50a", sp.Eq(d.result.lhs, doubled)))
    # and a check whose samples miss a branch fails for that reason alone
    check = d.checks[0]
    kept = tuple(s for s in check.samples if s["sigma_star_over_mu"] > -1)
    narrow = dataclasses.replace(check, samples=kept)
    report = d.run_check(narrow, narrow.samples, coverage=True)
    assert not report.passed and "never reach branch 1" in report.failure


def test_each_branch_of_1_51f_is_reached(outcomes) -> None:
    report = outcomes["1.51f"].verification.reports[0]  # its default run requires all nine
    assert report.passed, report.failure
    assert len(sp.piecewise_fold(chapter["1.51f"].result.rhs).args) == 9


@pytest.mark.parametrize("label", ["1.54", "1.56", "1.57", "1.61", "1.62"])
def test_a_perturbation_of_1e_18_fails_the_30_digit_checks(label: str) -> None:
    d = chapter[label]
    assert all(r.precision == "mpmath, 30 digits" for r in d.check())
    perturbed = type(d.result)(d.result.lhs, d.result.rhs * (1 + sp.Rational(1, 10**18)), evaluate=False)
    assert _fails(_with(label, perturbed))


def test_relative_error_keeps_the_working_precision() -> None:
    with mpmath.workdps(30):
        exact = mpmath.mpf(2) / 3
        assert relative_error(exact * (1 + mpmath.mpf("1e-18")), exact) == pytest.approx(1e-18, rel=1e-6)
        assert relative_error([exact], [exact * (1 + mpmath.mpf("1e-25"))]) > 0


def test_a_30_digit_check_that_returns_floats_fails() -> None:
    d = chapter["1.21d"]
    check = d.checks[0]

    def in_float64(derivation, p):
        closed, reference = check.run(derivation, p)
        return [float(x) for x in closed], reference

    lowered = dataclasses.replace(check, run=in_float64)
    report = d.run_check(lowered, lowered.samples)
    assert not report.passed and "float64" in report.failure


def test_an_inequality_check_must_give_its_slack() -> None:
    d = chapter["1.47"]
    plain = Check("rhs only", lambda derivation, p: (1.0, 1.0), {"seed": (0, 1)}, ({"seed": 0.5},))
    assert "Slack" in d.run_check(plain, plain.samples).failure
    # and an independent slack that goes negative means the states are not admissible
    negative = Check("bad", lambda derivation, p: Slack(-1.0, -1.0), {"seed": (0, 1)}, ({"seed": 0.5},))
    assert "not admissible" in d.run_check(negative, negative.samples).failure


def test_a_result_that_does_not_follow_from_its_steps_fails_verify() -> None:
    d = chapter["1.21a"]
    assert d.verify_conclusion().passed
    doubled = _with("1.21a", sp.Eq(d.result.lhs, 2 * d.result.rhs, evaluate=False))
    assert all(s.passed for s in doubled.verify_steps())  # every step alone still holds
    assert not doubled.verify_conclusion().passed


def test_a_check_call_that_runs_nothing_is_an_error() -> None:
    with pytest.raises(ValueError, match=r"no check of 1\.21a takes the parameters mu, sigma_star"):
        chapter["1.21a"].check({"sigma_star": 5, "mu": 1})
    with pytest.raises(ValueError, match=r"1\.1 has no numeric check"):
        chapter["1.1"].check()


def test_results_the_chapter_does_not_print_have_their_own_verdict() -> None:
    derived = {d.label for d in chapter if d.verdict == "derived"}
    assert {"1.5c", "1.11a", "1.14b", "1.16e", "1.16f"} <= derived
    for label in derived:
        d = chapter[label]
        assert d.printed is None and not d.agrees_with_printed() and d.note


def test_every_record_ends_in_its_result() -> None:
    failing = [d.label for d in chapter if not d.verify_conclusion().passed]
    assert not failing


def test_the_mutation_operators() -> None:
    operators = {m.operator for m in mutants(chapter["1.50a"])}
    assert {"rhs-negated", "rhs-x1.1", "lhs-x2", "branch-1", "branch-2", "branch-3"} <= operators
    assert any(o.startswith("rhs-tol-") for o in operators) and any(o.startswith("swap-") for o in operators)
    assert "relation-flipped" in {m.operator for m in mutants(chapter["1.47"])}
    assert "rhs-tol-1e-20" in {m.operator for m in mutants(chapter["1.61"])}


def test_mutants_of_a_sample_of_records_are_all_killed() -> None:
    # the whole registry runs in the slow set (and in CI: morphosym verify --mutants)
    outcomes = mutation_report(["1.21a", "1.31", "1.47", "1.61", "1.12"], jobs=1)
    survivors = [(o.label, o.operator, o.by) for o in outcomes if o.status not in ("killed", "equivalent")]
    assert not survivors
    assert [row[0] for row in kill_table(outcomes)] == ["1.21a", "1.31", "1.47", "1.61", "1.12"]
    equivalent = {(o.label, o.operator) for o in outcomes if o.status == "equivalent"}
    assert ("1.61", "lhs-x2") in equivalent  # 2 · 0 = 0: reported, not counted


@pytest.mark.slow
def test_every_mutant_of_the_registry_is_killed() -> None:
    outcomes = mutation_report(jobs=2)
    survivors = [(o.label, o.operator, o.by) for o in outcomes if o.status not in ("killed", "equivalent")]
    assert not survivors
