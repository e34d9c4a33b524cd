"""Kinematics, mass and the second law (§1.3.1, §1.3.2): one class per result, identities on
general matrices against numpy, the growth rate along a time-dependent G(t), (1.47) at random states."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from morphosym import chapter
from morphosym.symbols import G_dot_entries, G_entries

ENTRIES = st.lists(st.floats(-2.0, 2.0), min_size=9, max_size=9)


class TestGrowthRateFromMass:
    def test_the_check_sees_one_triple_product_changed_by_a_millionth(self) -> None:
        """The review's weak check: G near the identity hid a change of 1e-6 in one term of det G
        (2.4e-11 against a 1e-8 tolerance); with general G it fails the check."""
        d = chapter["1.39"]
        numerator, denominator = sp.fraction(d.result.rhs)
        product = G_entries[0] * G_entries[4] * G_entries[8]
        altered = denominator.xreplace({product: product * sp.Rational(1000001, 1000000)})
        assert altered != denominator
        assert d.check().passed
        assert not dataclasses.replace(d, result=sp.Eq(d.result.lhs, numerator / altered)).check().passed

    def test_the_printed_form_is_judged_itself(self) -> None:
        """A printed right side replaced by 0 no longer 'agrees' (the comparison ignored the print)."""
        d = chapter["1.39"]
        assert d.agrees_with_printed()
        assert not dataclasses.replace(d, printed=sp.Eq(d.printed.lhs, 0)).agrees_with_printed()
        doubled = sp.Eq(d.printed.lhs, 2 * d.printed.rhs)
        assert not dataclasses.replace(d, printed=doubled).agrees_with_printed()

    @given(ENTRIES, ENTRIES)
    def test_equals_the_trace_at_random_matrices(self, entries: list[float], rates: list[float]) -> None:
        growth = np.eye(3) * 3.0 + np.array(entries).reshape(3, 3)
        if abs(np.linalg.det(growth)) < 1e-2:
            return
        rate = np.array(rates).reshape(3, 3)
        values = {s.name: v for s, v in zip(G_entries, growth.ravel(), strict=True)}
        values.update({s.name: v for s, v in zip(G_dot_entries, rate.ravel(), strict=True)})
        expected = np.trace(rate @ np.linalg.inv(growth))
        assert chapter["1.39"].twin(**values) == pytest.approx(expected, rel=1e-9, abs=1e-9)

    def test_diagonal_growth_adds_the_rates_of_the_principal_stretches(self) -> None:
        result = chapter["1.39"].result.rhs
        diagonal = {g: 0 for i, g in enumerate(G_entries) if i not in (0, 4, 8)}
        diagonal.update({g: 0 for i, g in enumerate(G_dot_entries) if i not in (0, 4, 8)})
        g11, g22, g33 = G_entries[0], G_entries[4], G_entries[8]
        d11, d22, d33 = G_dot_entries[0], G_dot_entries[4], G_dot_entries[8]
        assert sp.simplify(result.subs(diagonal) - (d11 / g11 + d22 / g22 + d33 / g33)) == 0


class TestClausiusDuhem:
    def test_equivalent_to_the_entropy_imbalance(self) -> None:
        # the slack of (1.47) is θ (> 0) times the slack of (1.46): one holds exactly when the other does
        step = chapter["1.47"].verify_steps()[2]
        assert step.status == "symbolic"


class TestStressPowerSplit:
    @given(st.lists(st.floats(-1.0, 1.0), min_size=45, max_size=45))
    def test_holds_for_general_matrices(self, entries: list[float]) -> None:
        # non-symmetric, non-diagonal A, G, Ȧ, Ġ, T: both sides by numpy
        A, G, A_dot, G_dot, T = (np.array(entries[9 * k : 9 * k + 9]).reshape(3, 3) for k in range(5))
        A, G = A + 2.5 * np.eye(3), G + 2.5 * np.eye(3)
        F = A @ G
        lhs = np.sum(T * ((A_dot @ G + A @ G_dot) @ np.linalg.inv(F)))
        inverse_t = np.linalg.inv(A).T
        rhs = np.sum((T @ inverse_t) * A_dot) + np.sum((A.T @ T @ inverse_t) * (G_dot @ np.linalg.inv(G)))
        assert lhs == pytest.approx(rhs, rel=1e-9, abs=1e-9)


class TestGrowthLawDissipation:
    def test_the_target_term_can_be_negative(self) -> None:
        # the chapter's point, with the corrected sign: aligned T and T* make −Σ tᵢ tᵢ* negative
        twin = chapter["1.64"].twin
        aligned = twin(t1=1.0, t2=1.0, t3=0.0, t1_star=2.0, t2_star=2.0, t3_star=0.0, eta_bar=0.0)
        assert aligned < 0
        assert twin(t1=1.0, t2=1.0, t3=0.0, t1_star=2.0, t2_star=2.0, t3_star=0.0, eta_bar=2.5) >= 0


def test_the_mass_check_keeps_its_digits_at_the_edge_of_its_space() -> None:
    """The Cayley–Menger determinant of a small tetrahedron cancels by ten orders: evaluated in
    float64 it lost digits at scale_A = 0.5 (2e-9 against a 1e-9 tolerance, found by hypothesis)."""
    d = chapter["1.36"]
    report = d.run_check(d.checks[0], [{"scale_A": 0.5, "rho_r": 8.13574342791059}])
    assert report.passed and report.max_rel_error < 1e-11
