"""Growth laws on a material point (§1.3.4): one class per result (solve_ivp with complex-step
stresses), and the public material_point against the closed forms, with users' own energies."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from morphosym import chapter
from morphosym.constitutive import gent, mooney_rivlin, uniaxial_stress
from morphosym.growth import material_point
from morphosym.symbols import I1, alpha


class TestCauchyDisplacementEquilibrium:
    @settings(max_examples=15)
    @given(st.floats(0.6, 1.8), st.floats(-0.8, 1.5))
    def test_material_point_reaches_the_closed_form(self, stretch: float, target: float) -> None:
        run = material_point("cauchy", "displacement", target=target, stretch=stretch, t_end=40.0)
        expected = chapter["1.50a"].twin(**{"lambda": stretch}, sigma_star=target, mu=1.0)
        assert run.growth[-1] == pytest.approx(expected, rel=1e-8)
        assert run.stress[-1] == pytest.approx(target, abs=1e-8)


class TestCauchyDisplacementRate:
    def test_the_distance_from_homeostasis_falls_monotonically(self) -> None:
        run = material_point("cauchy", "displacement", target=-0.5, stretch=1.4, t_end=5.0)
        assert np.all(np.diff(run.distance) < 0)


class TestCauchyLoad:
    def test_grows_without_bound_above_the_target(self) -> None:
        run = material_point("cauchy", "load", target=0.2, load=0.5, t_end=30.0)
        assert run.escaped is not None and run.growth[-1] != run.growth[-1]  # NaN after the escape
        early = material_point("cauchy", "load", target=0.2, load=0.5, times=[1.0, 2.0])
        assert early.growth == pytest.approx(np.exp(0.3 * np.array([1.0, 2.0])), rel=1e-9)


class TestTaberConserved:
    def test_the_equilibrium_depends_on_the_initial_target(self) -> None:
        ends = []
        for initial in (0.3, 0.6):
            run = material_point("taber", "displacement", target=initial, stretch=1.2, t_end=60.0)
            assert run.distance[-1] < 1e-8  # T = T* at the end
            invariant = 1.0 * np.log(run.growth) - 1.0 * np.log(run.target)
            assert np.allclose(invariant, math.log(1.0) - math.log(initial), atol=1e-8)
            ends.append(run.growth[-1])
        assert abs(ends[0] - ends[1]) > 0.05


class TestTaberLoad:
    def test_material_point_matches(self) -> None:
        run = material_point("taber", "load", target=0.4, load=0.8, k=0.5, target_rate=2.0, t_end=60.0)
        expected = chapter["1.50f"].twin(gamma_0=1.0, sigma=0.8, sigma_star0=0.4, k=0.5, k_target=2.0)
        assert run.growth[-1] == pytest.approx(expected, rel=1e-8)


class TestTaberRate:
    def test_a_negative_target_rate_diverges(self) -> None:
        # b t* < −a µ(2α² + 1/α): the stresses separate
        run = material_point("taber", "displacement", target=1.0, stretch=1.2, target_rate=-5.0, t_end=3.0)
        finite = run.distance[np.isfinite(run.distance)]
        assert finite[-1] > 10 * finite[0]


class TestEshelbyDisplacementRate:
    def test_stable_only_with_the_opposite_sign(self) -> None:
        stable = material_point("eshelby", "displacement", target=-0.1, k=-1.0, stretch=1.2, t_end=30.0)
        assert stable.distance[-1] < 1e-9
        unstable = material_point("eshelby", "displacement", target=-0.1, k=1.0, stretch=1.2, t_end=5.0)
        assert unstable.escaped is not None


class TestEshelbyLoad:
    def test_no_homeostasis_under_load(self) -> None:
        run = material_point("eshelby", "load", target=-0.1, k=-1.0, load=0.5, t_end=40.0)
        assert run.escaped is not None


class TestPassiveLayer:
    def test_the_eshelby_law_also_converges_with_a_passive_layer(self) -> None:
        run = material_point(
            "eshelby", "load", target=-0.1, k=-1.0, load=0.5, passive_fraction=0.5, t_end=60.0
        )
        assert run.escaped is None and run.distance[-1] < 1e-8


class TestUserMaterials:
    @pytest.mark.parametrize(
        "energy", [mooney_rivlin(0.3, 0.2), gent(1.0, 10.0)], ids=["mooney-rivlin", "gent"]
    )
    def test_homeostasis_with_a_users_energy(self, energy: sp.Expr) -> None:
        law = sp.lambdify(alpha, uniaxial_stress(energy))
        from scipy.optimize import brentq

        target, stretch = 0.4, 1.3
        elastic = brentq(lambda a: law(a) - target, 0.5, 3.0, xtol=1e-15)
        run = material_point("cauchy", "displacement", target=target, stretch=stretch, W=energy, t_end=60.0)
        assert run.growth[-1] == pytest.approx(stretch / elastic, rel=1e-8)


class TestBadInput:
    @pytest.mark.parametrize(
        ("kwargs", "match"),
        [
            ({"law": "cauchi"}, "'law'"),
            ({"control": "force"}, "'control'"),
            ({"stretch": None}, "'stretch'"),
            ({"stretch": -1.0}, "'stretch'"),
            ({"mu": 0.0}, "'mu'"),
            ({"k": -1.0}, "'k'"),
            ({"g0": float("nan")}, "'g0'"),
            ({"passive_fraction": 0.5}, "'passive_fraction'"),
            ({"times": [2.0, 1.0]}, "'times'"),
            ({"W": "mu/2*(I1 - 3)"}, "'W'"),
            ({"W": sp.Symbol("mu") * (I1 - 3)}, "'W'"),
            ({"W": -(I1 - 3)}, "'W'"),
        ],
    )
    def test_clear_errors(self, kwargs: dict, match: str) -> None:
        arguments = {"law": "cauchy", "control": "displacement", "target": 0.1, "stretch": 1.1}
        arguments.update(kwargs)
        with pytest.raises(ValueError, match=match):
            material_point(**arguments)

    def test_eshelby_rate_must_be_nonzero_and_taber_target_positive(self) -> None:
        with pytest.raises(ValueError, match="'k'"):
            material_point("eshelby", "displacement", target=0.1, k=0.0, stretch=1.1)
        with pytest.raises(ValueError, match="'target'"):
            material_point("taber", "displacement", target=-0.1, stretch=1.1)
