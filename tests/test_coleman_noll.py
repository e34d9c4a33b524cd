"""The Coleman–Noll procedure (§1.3.5): one class per result, checked along the process (1.58) at 30
digits; the Mandel stress case by case; the (1.61) sign erratum; the sign analysis after (1.64)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from morphosym import chapter
from morphosym.symbols import A_entries, T_entries, principal_stresses, target_stresses

STRESSES = st.lists(st.floats(-3.0, 3.0), min_size=6, max_size=6)


def _mandel_minus_cauchy(A: np.ndarray, T: np.ndarray) -> np.ndarray:
    values = {s.name: float(v) for s, v in zip(T_entries, T.ravel(), strict=True)}
    values |= {s.name: float(v) for s, v in zip(A_entries, A.ravel(), strict=True)}
    return chapter["1.61a"].twin(J_A=float(np.linalg.det(A)), **values)


class TestReducedInequality:
    def test_the_printed_sign_of_the_heat_term_fails_the_check(self) -> None:
        d = chapter["1.61"]
        report = dataclasses.replace(d, result=d.printed).check()
        assert not report.passed and report.max_rel_error > 1e-3


class TestMandelStress:
    @given(st.lists(st.floats(0.5, 2.0), min_size=2, max_size=2), STRESSES)
    def test_diagonal_incompressible_mandel_is_cauchy(
        self, stretches: list[float], stresses: list[float]
    ) -> None:
        A = np.diag([stretches[0], stretches[1], 1 / (stretches[0] * stretches[1])])
        assert np.allclose(_mandel_minus_cauchy(A, np.diag(stresses[:3])), 0, atol=1e-12)

    @given(st.integers(0, 10_000))
    def test_a_symmetric_stretch_of_an_isotropic_material_commutes(self, seed: int) -> None:
        rng = np.random.default_rng(seed)
        M = rng.uniform(-0.4, 0.4, (3, 3))
        V = np.eye(3) + (M + M.T) / 2
        V /= np.cbrt(np.linalg.det(V))  # J_A = 1, A = V symmetric
        B = V @ V
        T = 1.3 * B - 0.4 * B @ B + 0.7 * np.eye(3)  # an isotropic T(B)
        assert np.allclose(_mandel_minus_cauchy(V, T), 0, atol=1e-10)

    def test_a_rotation_that_does_not_commute_with_T_separates_them(self) -> None:
        V = np.diag([1.2, 1 / 1.2, 1.0])
        A = V @ Rotation.from_euler("z", 30, degrees=True).as_matrix()
        T = 2.0 * V @ V - np.eye(3)
        difference = _mandel_minus_cauchy(A, T)
        assert np.max(np.abs(difference)) > 0.1

    def test_volume_change_scales_the_mandel_stress(self) -> None:
        A = np.diag([1.1, 1.2, 1.3])  # J_A = 1.716
        T = np.diag([1.0, -2.0, 0.5])
        assert np.allclose(_mandel_minus_cauchy(A, T), (np.linalg.det(A) - 1) * T)


class TestDissipationSign:
    @given(STRESSES)
    def test_negative_exactly_inside_the_ball(self, values: list[float]) -> None:
        t, s = np.array(values[:3]), np.array(values[3:])
        inputs = {x.name: v for x, v in zip(principal_stresses, t, strict=True)}
        inputs |= {x.name: v for x, v in zip(target_stresses, s, strict=True)}
        value = chapter["1.64a"].twin(**inputs)
        assert value == pytest.approx(chapter["1.64"].twin(eta_bar=0.0, **inputs), abs=1e-9)
        inside = np.linalg.norm(t - s / 2) < np.linalg.norm(s) / 2
        if abs(np.linalg.norm(t - s / 2) - np.linalg.norm(s) / 2) > 1e-6:
            assert (value < 0) == inside
