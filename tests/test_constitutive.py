"""Hyperelastic stress from a strain energy (§1.3.3): the API against finite differences and virtual
work, the four energies, the chapter's normalisations, bad energies and hostile text."""

from __future__ import annotations

import math
from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from morphosym import constitutive, rod
from morphosym.symbols import I1, I2, alpha, mu, p_lagrange

# exact constants, so that the 30-digit comparisons are not limited by double-precision inputs
NUMERIC = {
    "neo-hookean": constitutive.neo_hookean(sp.Rational(13, 10)),
    "mooney-rivlin": constitutive.mooney_rivlin(sp.Rational(7, 10), sp.Rational(2, 5)),
    "gent": constitutive.gent(sp.Rational(11, 10), 20),
    "fung": constitutive.fung(sp.Rational(9, 10), sp.Rational(3, 5)),
}


def _unimodular(entries: list[float]) -> np.ndarray:
    matrix = np.eye(3) + 0.4 * np.array(entries).reshape(3, 3)
    det = np.linalg.det(matrix)
    if abs(det) < 0.2:
        matrix = np.eye(3) + 0.1 * np.array(entries).reshape(3, 3)
        det = np.linalg.det(matrix)
    matrix = matrix / np.cbrt(det)
    return matrix if np.linalg.det(matrix) > 0 else -matrix


class TestHyperelasticStress:
    @pytest.mark.parametrize("name", sorted(NUMERIC))
    @given(st.lists(st.floats(-1.0, 1.0), min_size=9, max_size=9))
    def test_matches_finite_differences_of_W(self, name: str, entries: list[float]) -> None:
        # (1.48) with p = 0 is (∂W/∂A) Aᵀ; ∂W/∂A by central differences of W(I1(A Aᵀ), I2(A Aᵀ))
        energy = sp.lambdify((I1, I2), NUMERIC[name], "math")
        A = _unimodular(entries)

        def W(matrix: np.ndarray) -> float:
            B = matrix @ matrix.T
            first = np.trace(B)
            return energy(first, (first**2 - np.trace(B @ B)) / 2)

        step = 1e-6
        gradient = np.zeros((3, 3))
        for i in range(3):
            for j in range(3):
                shift = np.zeros((3, 3))
                shift[i, j] = step
                gradient[i, j] = (W(A + shift) - W(A - shift)) / (2 * step)
        stress, pressure = constitutive.cauchy_stress(NUMERIC[name], sp.Matrix(A))
        closed = np.array(stress.subs(pressure, 0), dtype=float)
        assert np.allclose(closed, gradient @ A.T, rtol=1e-6, atol=1e-6 * np.abs(gradient).max())
        assert np.allclose(closed, closed.T, atol=1e-9)  # isotropy: T is symmetric

    @pytest.mark.parametrize("name", sorted(NUMERIC))
    @given(st.floats(0.3, 2.5))
    def test_uniaxial_law_is_virtual_work(self, name: str, stretch: float) -> None:
        # σ = α dŴ/dα, Ŵ(α) = W(I1, I2) at A = diag(α, α^-1/2, α^-1/2), by mpmath differentiation
        law = sp.lambdify(alpha, constitutive.uniaxial_stress(NUMERIC[name]), "mpmath")
        energy = sp.lambdify((I1, I2), NUMERIC[name], "mpmath")
        with mpmath.workdps(30):
            x = mpmath.mpf(stretch)
            reference = x * mpmath.diff(lambda y: energy(y**2 + 2 / y, 2 * y + 1 / y**2), x)
            assert abs(law(x) - reference) <= 1e-20 * (1 + abs(reference))

    def test_pressure_is_the_lagrange_multiplier(self) -> None:
        stress, pressure = constitutive.cauchy_stress(constitutive.neo_hookean(), sp.eye(3))
        assert pressure == p_lagrange
        assert sp.simplify(stress - (mu - p_lagrange) * sp.eye(3)) == sp.zeros(3)


class TestNormalisations:
    def test_three_laws_of_the_chapter(self) -> None:
        # §1.2: µ(α² − 1/α) is W = µ/2 (I1 − 3); (1.49) as printed doubles it; Fig 1.5 is W = µ/6 (I1 − 3)
        section_1_2 = constitutive.uniaxial_stress(constitutive.neo_hookean())
        assert sp.simplify(section_1_2 - rod.NEO_HOOKEAN) == 0
        printed = constitutive.uniaxial_stress(mu * (I1 - 3))
        assert sp.simplify(printed - 2 * rod.NEO_HOOKEAN) == 0
        figure = constitutive.uniaxial_stress(mu / 6 * (I1 - 3))
        assert sp.simplify(figure - mu / 3 * (alpha**2 - 1 / alpha)) == 0
        assert sp.diff(figure, alpha).subs(alpha, 1) == mu  # Fig 1.5's µ is Young's modulus

    def test_mooney_rivlin_closed_form(self) -> None:
        c1, c2 = sp.symbols("C1 C2", positive=True)
        law = constitutive.uniaxial_stress(constitutive.mooney_rivlin())
        assert sp.simplify(law - 2 * (c1 + c2 / alpha) * (alpha**2 - 1 / alpha)) == 0

    def test_gent_and_fung_tend_to_neo_hookean(self) -> None:
        shear = sp.Symbol("mu", positive=True)
        gent = constitutive.uniaxial_stress(constitutive.gent())
        assert sp.simplify(sp.limit(gent, sp.Symbol("J_m", positive=True), sp.oo) - rod.NEO_HOOKEAN) == 0
        fung = constitutive.uniaxial_stress(constitutive.fung(c=shear))
        assert sp.simplify(sp.limit(fung, sp.Symbol("b_F", positive=True), 0) - rod.NEO_HOOKEAN) == 0


class TestBadEnergies:
    @pytest.mark.parametrize(
        ("W", "match"),
        [
            ("mu*(I1 - 3)", "parse_energy"),
            (3.0, "SymPy expression"),
            (mu * (alpha**2 - 1), "only through the invariants"),
            (mu, "not a function of the invariants"),
            (sp.Matrix([I1]), "SymPy expression"),
            (sp.Derivative(sp.Function("f")(I1), I1), "explicit expression"),
        ],
    )
    def test_refused_with_a_reason(self, W, match: str) -> None:
        with pytest.raises(ValueError, match=match):
            constitutive.uniaxial_stress(W)

    @pytest.mark.parametrize(
        ("A", "match"),
        [([[1, 0], [0, 1]], "3x3"), (np.diag([2.0, 1.0, 1.0]), "incompressible"), ("eye", "3x3")],
    )
    def test_bad_deformation(self, A, match: str) -> None:
        with pytest.raises(ValueError, match=match):
            constitutive.cauchy_stress(constitutive.neo_hookean(), A)


class TestParseEnergy:
    @pytest.mark.parametrize(
        ("text", "expected"),
        [
            ("mu/2*(I1 - 3)", constitutive.neo_hookean()),
            ("C1*(I1 - 3) + C2*(I2 - 3)", constitutive.mooney_rivlin()),
            ("-mu*J_m/2*log(1 - (I1 - 3)/J_m)", constitutive.gent()),
            ("c/(2*b_F)*(exp(b_F*(I1 - 3)) - 1)", constitutive.fung()),
            ("0.5*(I1-3)**2 + sqrt(I2)", sp.Float(0.5) * (I1 - 3) ** 2 + sp.sqrt(I2)),
        ],
    )
    def test_reads_the_four_energies(self, text: str, expected: sp.Expr) -> None:
        assert sp.simplify(constitutive.parse_energy(text) - expected) == 0

    @pytest.mark.parametrize(
        "text",
        [
            "__import__('os').system('touch HACKED')",
            "open('HACKED', 'w').write('x')",
            "I1.__class__.__mro__",
            "exp.__globals__",
            "(lambda: 1)()",
            "[c for c in ().__class__.__bases__]",
            "eval('1')",
            "sympify('I1')",
            "I1 if I2 else 0",
            "'I1'",
            "b'I1'",
            "I1[0]",
            "exp(I1, base=2)",
            "__builtins__",
            "_secret*I1",
            "9**9**9",
            "((9**99)**99)**99",
            "I1 = 3",
            "import os",
            "I1; I2",
            "x" * 501,
            "I1 @ I2",
            "not I1",
            "I1 < I2",
        ],
    )
    def test_hostile_text_is_refused_and_never_run(self, text: str, tmp_path: Path, monkeypatch) -> None:
        monkeypatch.chdir(tmp_path)
        with pytest.raises(ValueError):
            constitutive.parse_energy(text)
        assert not (tmp_path / "HACKED").exists()

    def test_named_constants_are_positive_symbols(self) -> None:
        energy = constitutive.parse_energy("k1*(I1 - 3)")
        (constant,) = energy.free_symbols - {I1}
        assert constant.name == "k1" and constant.is_positive
        assert math.isclose(float(constitutive.uniaxial_stress(energy).subs({constant: 1, alpha: 2})), 7.0)
