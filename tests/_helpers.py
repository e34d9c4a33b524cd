"""Shared test helpers: hypothesis strategies drawn from a check's own sample space."""

from __future__ import annotations

from collections.abc import Mapping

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


#: hypothesis examples per check in the default run (tests/test_registry.py::test_checks_at_drawn_parameters);
#: the slow set (``pytest -m slow``) draws many more for every record
DEFAULT_EXAMPLES = 6
