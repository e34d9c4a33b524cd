"""Shared test helpers: hypothesis strategies drawn from a check's own sample space."""

from __future__ import annotations

from collections.abc import Mapping

from hypothesis import given, settings
from hypothesis import strategies as st

from morphosym import Derivation, chapter


def space_strategy(space: Mapping[str, tuple[float, float]]) -> st.SearchStrategy[dict[str, float]]:
    """Parameter sets drawn uniformly from a check's admissible sample space."""
    return st.fixed_dictionaries(
        {
            name: st.floats(low, high, allow_nan=False, allow_infinity=False)
            for name, (low, high) in space.items()
        }
    )


def run_check(label: str, index: int, params: Mapping[str, float]) -> None:
    """Run check ``index`` of ``label`` at ``params`` and assert that it passes."""
    derivation: Derivation = chapter[label]
    check = derivation.checks[index]
    report = derivation.run_check(check, [params])
    assert report.passed, (label, check.method, params, report.max_rel_error, report.details)


def drawn_checks(label: str, max_examples: int | None = None):
    """A test running every check of ``label`` at hypothesis-drawn parameters of its own space.

    ``max_examples`` lowers the profile's number of examples for a check that runs a whole
    simulation per example (the profile's value, 100, applies otherwise).
    """

    @given(data=st.data())
    def test_checks_at_drawn_parameters(self, data: st.DataObject) -> None:
        for index, check in enumerate(chapter[label].checks):
            params = data.draw(space_strategy(check.space), label=check.method)
            run_check(label, index, params)

    if max_examples is not None:
        test_checks_at_drawn_parameters = settings(max_examples=max_examples)(test_checks_at_drawn_parameters)
    return test_checks_at_drawn_parameters
