"""Inputs that cannot hurt: no user text is executed, the symbolic work is bounded, and bad input is
a ValueError that names the public parameter and its range, never a traceback from deep inside."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from morphosym import constitutive, growth, rod, tumour
from morphosym.symbols import I1, I2

HOSTILE = "__import__('os').system('touch /tmp/morphosym-was-hacked')"


@pytest.mark.parametrize(
    "build",
    [
        lambda: constitutive.neo_hookean(HOSTILE),
        lambda: constitutive.mooney_rivlin(HOSTILE, 1.0),
        lambda: constitutive.mooney_rivlin(1.0, HOSTILE),
        lambda: constitutive.gent(1.0, HOSTILE),
        lambda: constitutive.fung(HOSTILE, 1.0),
        lambda: constitutive.cauchy_stress(
            constitutive.neo_hookean(), [[HOSTILE, 0, 0], [0, 1, 0], [0, 0, 1]]
        ),
        lambda: constitutive.cauchy_stress(HOSTILE, np.eye(3)),
        lambda: constitutive.parse_energy(HOSTILE),
    ],
)
def test_no_user_text_is_ever_executed(build, tmp_path) -> None:
    marker = "/tmp/morphosym-was-hacked"
    with pytest.raises(ValueError):
        build()
    assert not __import__("os").path.exists(marker)


@pytest.mark.parametrize(
    ("energy", "limit"),
    [
        (I1 ** (I2**100), "exponent"),
        ((I1 + I2) ** 20, "degree 20"),
        (sp.exp(I1**100), "degree 100"),
        (sum(sp.Symbol(f"c{j}", positive=True) * I1 ** (j % 4) for j in range(200)), "operations"),
    ],
)
def test_explosive_energies_are_refused_at_once(energy, limit: str) -> None:
    for use in (
        lambda: constitutive.cauchy_stress(energy, sp.eye(3)),
        lambda: constitutive.uniaxial_stress(energy),
        lambda: rod.walls_stress(1.0, energy),
    ):
        with pytest.raises(ValueError, match=limit):
            use()


def test_the_bounds_leave_the_usual_energies_alone() -> None:
    for energy in (
        constitutive.neo_hookean(),
        constitutive.mooney_rivlin(),
        constitutive.gent(),
        constitutive.fung(),
        constitutive.parse_energy("c1*(I1-3) + c2*(I1-3)**2 + c3*(I1-3)**3 + d*(I2-3)"),  # Yeoh-like
    ):
        assert constitutive.uniaxial_stress(energy).has(sp.Symbol("alpha", positive=True))


@pytest.mark.parametrize(
    ("matrix", "word"),
    [
        (np.diag([math.nan, 1.0, 1.0]), "finite"),
        (np.diag([math.inf, 1.0, 0.0]), "finite"),
        (np.eye(2), "3x3"),
        ([[1, 0, 0], [0, 1, 0], [0, 0, "1"]], "real numbers"),
        (np.diag([2.0, 1.0, 1.0]), "det A = 1"),
    ],
)
def test_the_deformation_is_validated_as_numbers(matrix, word: str) -> None:
    with pytest.raises(ValueError, match=f"parameter 'A'.*{word}|{word}"):
        constitutive.cauchy_stress(constitutive.neo_hookean(1.0), matrix)


@pytest.mark.parametrize(
    ("build", "name"),
    [
        (lambda: constitutive.neo_hookean(-1.0), "'mu'"),
        (lambda: constitutive.gent(1.0, 0), "'jm'"),
        (lambda: constitutive.fung(1.0, math.inf), "'b'"),
        (lambda: constitutive.mooney_rivlin(math.nan, 0.0), "'c1'"),
    ],
)
def test_constants_are_validated(build, name: str) -> None:
    with pytest.raises(ValueError, match=name):
        build()


def _point(**changes):
    options = {"target": -0.3, "stretch": 1.0, "k": 2.0, "t_end": 10.0}
    options.update(changes)
    return growth.material_point("cauchy", "displacement", **options)


@pytest.mark.parametrize(
    ("changes", "name"),
    [
        ({"stretch": 1e308}, "'stretch'"),
        ({"g0": 1e-300}, "'g0'"),
        ({"stretch": 1e80, "g0": 1e-80}, "'stretch' and 'g0'"),
        ({"times": np.array([])}, "'times'"),
        ({"times": np.array([2.0, 1.0])}, "'times'"),
        ({"t_end": math.nan}, "'t_end'"),
        ({"k": -1.0}, "'k'"),
    ],
)
def test_the_material_point_names_the_parameter(changes, name: str) -> None:
    with pytest.raises(ValueError, match=name):
        _point(**changes)


def test_the_material_point_runs_long_and_fast() -> None:
    # a million relaxation times: the stiff integrator (LSODA) is at homeostasis, not stuck
    long = _point(t_end=1e6)
    short = _point(t_end=20.0)
    assert long.growth[-1] == pytest.approx(short.growth[-1], rel=1e-8)
    assert abs(long.stress[-1] + 0.3) < 1e-8


def test_the_public_functions_name_their_own_parameters() -> None:
    with pytest.raises(ValueError, match="'kappa_u0'"):
        tumour.front_1d(1.0, 0.2, 1.0, math.nan)
    with pytest.raises(ValueError, match="'kappa_u0'"):
        tumour.crossover_time(0.2, 1.0, -1.0)
    with pytest.raises(ValueError, match="'Ub'"):
        tumour.sphere_critical_radius(1.0, 1.0, -1.0)
    with pytest.raises(ValueError, match=r"Ub=1\.0"):
        tumour.sphere_necrotic_radius(1.0, 1.0, 1.0, 1.0)  # b < b_cr: no core
    with pytest.raises(ValueError, match="'law'"):
        rod.walls_stress(1.0, np.array([1.0, math.nan]))
    with pytest.raises(ValueError, match="'modulus'"):
        rod.walls_stress(1.0, "hooke", -2.0)


def test_a_tiny_tumour_grows_correctly() -> None:
    tiny = tumour.layered(L0=1e-50)
    assert tiny.L0 == 1e-50 and tiny.l(0.0) > 0
    assert tiny.l(50.0) > tiny.l(0.0) * 1e15  # exponential growth from almost nothing
