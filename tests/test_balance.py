"""The balance laws (§1.3.2): one class per result; every local form against its integral statement
on a material interval moved by the flow, the angular momentum on a box, the (1.43) sign erratum."""

from __future__ import annotations

import dataclasses

import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from morphosym import chapter

REALS = st.floats(-5.0, 5.0)


class TestMomentumLocal:
    def test_the_compliant_source_cancels_with_the_mass_balance(self) -> None:
        d = chapter["1.41"]
        steps = d.verify_steps()
        assert d.steps[0].premise  # Reynolds' transport theorem for ρ, stated
        assert steps[4].status == "symbolic"  # (ρv)˙ + ρv ∇·v − γρv = ρv̇, from the mass balance
        assert d.steps[4].by == (3,)


class TestAngularMomentum:
    @given(REALS)
    def test_a_symmetric_stress_has_no_residual(self, value: float) -> None:
        assert chapter["1.42"].twin(T23=value, T32=value) == 0.0

    def test_the_printed_symmetry_is_the_vanishing_residual(self) -> None:
        assert chapter["1.42"].agrees_with_printed()


class TestEnergyIntegral:
    def test_the_printed_sign_of_the_heat_flux_fails_the_check(self) -> None:
        d = chapter["1.43"]
        printed = dataclasses.replace(d, result=d.printed)
        report = printed.check()
        assert not report.passed and report.max_rel_error > 1e-3

    def test_the_correction_is_the_sign_of_the_flux_only(self) -> None:
        d = chapter["1.43"]
        difference = sp.simplify(d.printed.rhs - d.result.rhs)
        assert difference.free_symbols == {sp.Symbol("H_q", real=True)} and difference == 2 * sp.Symbol(
            "H_q", real=True
        )


class TestEnergyLocal:
    def test_no_momentum_source_survives(self) -> None:
        assert "p_bar" not in {s.name for s in chapter["1.44"].result.free_symbols}


@pytest.mark.parametrize("label", ["1.40", "1.45"])
def test_the_integral_statements_are_definitions(label: str) -> None:
    assert chapter[label].verdict == "definition"
