"""The growing rod of §1.2: one class per result, closed forms against independent numerics.

Each class draws parameters with hypothesis (100 examples) from the sample space of each of its
record's checks and runs the check there; the result-specific tests add properties that the chapter
states, values known independently (the golden ratio root), and bad input.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from morphosym import chapter, rod
from morphosym.symbols import alpha, alpha_dot, k, mu, sigma_star


# --------------------------------------------------------------------------- §1.2.1 elastic
class TestHookeRodPosition:
    def test_rejects_a_stress_that_would_make_the_stretch_negative(self) -> None:
        with pytest.raises(ValueError, match="sigma must exceed -E"):
            chapter["1.2"].twin(sigma=-2.0, E=1.0, S0=1.0)


class TestNeoHookeanRodStretch:
    @given(st.floats(-1e6, 1e6, allow_nan=False), st.floats(0.01, 100.0))
    def test_stretch_carries_the_stress(self, stress: float, modulus: float) -> None:
        # residual of the primitive law at the closed-form root
        stretch = rod.neo_hookean_stretch(stress, modulus)
        assert stretch > 0
        law = modulus * (stretch**2 - 1 / stretch)
        assert law == pytest.approx(stress, rel=1e-11, abs=1e-11 * modulus)

    def test_arrays_broadcast_and_the_branches_join(self) -> None:
        split = 3 / 4 ** (1 / 3)
        ratios = np.array(
            [
                np.nextafter(-1.0, -2),
                -1.0,
                np.nextafter(-1.0, 0),
                -1e-300,
                0.0,
                1e-300,
                np.nextafter(split, 0),
                split,
                np.nextafter(split, 3),
            ]
        )
        stretch = rod.neo_hookean_stretch(ratios * 2.0, 2.0)
        assert stretch.shape == ratios.shape and np.all(np.isfinite(stretch))
        assert np.all(np.diff(stretch) >= -1e-15)  # monotone across the branch boundaries

    def test_no_warning_at_any_stress(self) -> None:
        with np.errstate(all="raise"):
            rod.neo_hookean_stretch(np.linspace(-50, 50, 1001), 1.0)


# --------------------------------------------------------------------------- §1.2.2 pure growth
class TestUniformGrowthStretch:
    def test_the_printed_form_misses_the_initial_condition(self) -> None:
        d = chapter["1.3a"]
        assert d.verdict == "erratum" and d.twin(t=0.0) == 1.0
        printed = dataclasses.replace(d, result=d.printed)
        assert not printed.check().passed  # γ = t fails against the ODE with γ(0) = 1


class TestExponentialGrowthLength:
    def test_the_mpmath_check_has_thirty_digits(self) -> None:
        report = chapter["1.3d"].check().reports[1]
        assert report.passed and report.max_rel_error < 1e-25


class TestTipStepExtension:
    def test_extension_is_the_same_at_every_step(self) -> None:
        lengths = rod.pure_tip_growth._tip_stepping(3.0, 1.0, 0.7, 0.05, 40)
        increments = np.diff(lengths)
        assert np.ptp(increments) < 1e-12 * increments.mean()


class TestTipExtensionLaw:
    def test_the_discrete_process_converges_at_first_order(self) -> None:
        d = chapter["1.5b"]
        table = d.checks[1].details(d, {"a": 1.0, "k": 1.0, "L0_over_a": 2.0, "kdt": 0.1})
        orders = [float(line.split()[-1]) for line in table.splitlines()[3:]]
        assert orders and all(abs(order - 1.0) < 0.05 for order in orders)

    def test_before_the_rod_outgrows_the_zone_it_grows_exponentially(self) -> None:
        # the closed form is for l >= a; the simulation shows the earlier exponential phase
        times = np.linspace(0.0, 0.5, 6)
        lengths = rod.pure_tip_growth._tip_continuum(0.5, 1.0, 1.0, times)
        assert np.allclose(lengths, 0.5 * np.exp(times), rtol=1e-9)

    def test_public_rate(self) -> None:
        assert rod.tip_extension_rate(2.0, 0.5) == pytest.approx(1.0)
        assert rod.tip_extension_rate(np.array([1.0, 2.0]), 3.0).tolist() == [3.0, 6.0]


class TestTipLengthBothPhases:
    def test_phases(self) -> None:
        # shorter than the zone: exponential until l = a at t = ln 2, then slope k a
        early, late = rod.tip_length(np.array([0.5, 3.0]), 0.5, 1.0, 1.0)
        assert early == pytest.approx(0.5 * math.exp(0.5))
        assert late == pytest.approx(1.0 + (3.0 - math.log(2.0)))
        # longer than the zone: linear from the start
        assert rod.tip_length(2.0, 3.0, 1.0, 0.5) == pytest.approx(3.0 + 0.5 * 1.0 * 2.0)

    def test_continuous_at_the_crossing(self) -> None:
        crossing = math.log(1.0 / 0.3) / 2.0
        below, above = rod.tip_length(
            np.array([crossing * (1 - 1e-12), crossing * (1 + 1e-12)]), 0.3, 1.0, 2.0
        )
        assert below == pytest.approx(1.0, rel=1e-10) and above == pytest.approx(1.0, rel=1e-10)


# --------------------------------------------------------------------------- §1.2.4 walls
class TestWallsHookeStress:
    def test_public_function_matches_the_record(self) -> None:
        times = np.array([0.0, 1.0, 9.0])
        assert np.allclose(rod.walls_stress(times, "hooke", 2.0), [0.0, -1.0, -1.8])
        assert rod.walls_stress(0.0, "neo-hookean", 1.0) == 0.0


class TestWallsNeoHookeanLaw:
    def test_the_printed_plus_sign_fails_the_energy_check(self) -> None:
        d = chapter["1.18b"]
        assert not dataclasses.replace(d, result=d.printed).check().passed


class TestWallsNeoHookeanStress:
    def test_the_literal_reading_is_not_stress_free(self) -> None:
        d = chapter["1.19"]
        literal = dataclasses.replace(d, result=d.printed)
        assert literal.twin(t=0.0, mu=1.0) == 2.0 and not literal.check().passed


# --------------------------------------------------------------------------- homeostasis
class TestHomeostaticStretchRate:
    def test_the_printed_form_holds_only_for_k_equal_to_one(self) -> None:
        d = chapter["1.21"]
        printed = dataclasses.replace(
            d, result=sp.Eq(alpha_dot, alpha * sigma_star - mu * (alpha**3 - 1)), parameters=d.parameters
        )
        check = d.checks[0]
        at = {"sigma_star_over_mu": 1.5, "mu": 1.0}
        assert printed.run_check(check, [{**at, "k": 1.0}]).passed
        assert not printed.run_check(check, [{**at, "k": 2.0}]).passed
        assert k in d.result.rhs.free_symbols


class TestHomeostaticEquilibrium:
    def test_golden_ratio(self) -> None:
        # σ* = 2µ: α³ − 2α − 1 = (α + 1)(α² − α − 1), so α* is the golden ratio
        assert rod.homeostatic_stretch(2.0, 1.0) == pytest.approx((1 + math.sqrt(5)) / 2, rel=1e-15)

    def test_no_target_stress_no_stretch(self) -> None:
        assert rod.homeostatic_stretch(0.0, 3.0) == 1.0

    @given(st.floats(-1e4, 1e4, allow_nan=False), st.floats(0.01, 100.0))
    def test_equilibrium_residual(self, target: float, modulus: float) -> None:
        root = rod.homeostatic_stretch(target, modulus)
        assert root * target == pytest.approx(modulus * (root**3 - 1), rel=1e-10, abs=1e-10 * modulus)


class TestHomeostaticEquilibriumSide:
    @given(st.floats(-100, 100, allow_nan=False).filter(lambda x: abs(x) > 1e-6))
    def test_side_of_one(self, target: float) -> None:
        assert np.sign(rod.homeostatic_stretch(target, 1.0) - 1.0) == np.sign(target)


class TestHomeostaticStability:
    def test_always_stable(self) -> None:
        d = chapter["1.21d"]
        stretches = np.logspace(-3, 3, 50)
        assert np.all(d.twin(k=1.0, mu=1.0, alpha_star=stretches) < 0)


# --------------------------------------------------------------------------- bad input
BAD_INPUT = [
    (rod.walls_stress, {"t": -1.0, "law": "hooke", "modulus": 1.0}, "'t'"),
    (rod.walls_stress, {"t": 1.0, "law": "hooke", "modulus": 0.0}, "'modulus'"),
    (rod.walls_stress, {"t": 1.0, "law": "neo-hookean", "modulus": -2.0}, "'modulus'"),
    (rod.walls_stress, {"t": math.nan, "law": "hooke", "modulus": 1.0}, "'t'"),
    (rod.walls_stress, {"t": 1.0, "law": "mooney", "modulus": 1.0}, "'law'"),
    (rod.walls_stress, {"t": np.array([0.0, -1.0]), "law": "hooke", "modulus": 1.0}, "'t'"),
    (rod.homeostatic_stretch, {"sigma_star": 1.0, "mu": 0.0}, "'mu'"),
    (rod.homeostatic_stretch, {"sigma_star": 1.0, "mu": -1.0}, "'mu'"),
    (rod.homeostatic_stretch, {"sigma_star": math.nan, "mu": 1.0}, "'sigma_star'"),
    (rod.homeostatic_stretch, {"sigma_star": math.inf, "mu": 1.0}, "'sigma_star'"),
    (rod.homeostatic_stretch, {"sigma_star": "two", "mu": 1.0}, "'sigma_star'"),
    (rod.neo_hookean_stretch, {"sigma": 1.0, "mu": math.nan}, "'mu'"),
    (rod.neo_hookean_stretch, {"sigma": -1e250, "mu": 1.0}, "sigma/mu"),
    (rod.homeostatic_stretch, {"sigma_star": 1e250, "mu": 1e-10}, "sigma_star/mu"),
    (rod.tip_length, {"t": -1.0, "L0": 1.0, "a": 1.0, "k": 1.0}, "'t'"),
    (rod.tip_length, {"t": 1.0, "L0": 0.0, "a": 1.0, "k": 1.0}, "'L0'"),
    (rod.tip_length, {"t": 1.0, "L0": 1.0, "a": 1.0, "k": math.nan}, "'k'"),
    (rod.tip_extension_rate, {"a": 0.0, "k": 1.0}, "'a'"),
    (rod.tip_extension_rate, {"a": 1.0, "k": -1.0}, "'k'"),
    (rod.tip_extension_rate, {"a": math.nan, "k": 1.0}, "'a'"),
]


@pytest.mark.parametrize(("function", "kwargs", "name"), BAD_INPUT)
def test_bad_input_names_the_parameter_and_its_range(function, kwargs, name) -> None:
    with pytest.raises(ValueError, match=name) as error:
        function(**kwargs)
    message = str(error.value)
    assert "must" in message and "got" in message


def test_arrays_are_accepted_everywhere() -> None:
    times = np.linspace(0.0, 5.0, 11)
    assert rod.walls_stress(times, "neo-hookean", 2.0).shape == (11,)
    assert rod.homeostatic_stretch(np.linspace(-3, 3, 7), np.array([[1.0], [2.0]])).shape == (2, 7)


class TestHomeostasisAnyLaw:
    def test_reduces_to_the_neo_hookean_rate(self) -> None:
        from morphosym.constitutive import neo_hookean

        state = rod.homeostasis(neo_hookean(1.5), 0.7, k=2.0)
        assert state.alpha_star == pytest.approx(rod.homeostatic_stretch(0.7, 1.5), rel=1e-13)
        expected = chapter["1.21d"].twin(k=2.0, mu=1.5, alpha_star=state.alpha_star)
        assert state.rate == pytest.approx(expected, rel=1e-12)

    @pytest.mark.parametrize("name", ["mooney-rivlin", "gent", "fung"])
    def test_a_users_rod_between_walls_reaches_its_homeostasis(self, name: str) -> None:
        from scipy.integrate import solve_ivp

        from morphosym.constitutive import ENERGIES, uniaxial_stress

        constants = {"mooney-rivlin": (0.3, 0.2), "gent": (1.0, 10.0), "fung": (1.0, 0.5)}[name]
        W = ENERGIES[name](*constants)
        state = rod.homeostasis(W, -0.3, k=1.5)
        law = sp.lambdify(alpha, uniaxial_stress(W))
        # (1.20) itself between walls, γ(0) = 1, α = 1/γ
        path = solve_ivp(
            lambda _, g: [1.5 * g[0] * (law(1.0 / g[0]) - (-0.3))], (0.0, 60.0), [1.0], rtol=1e-12, atol=1e-14
        )
        assert path.y[0, -1] == pytest.approx(state.gamma_star, rel=1e-8)
        assert state.rate < 0

    def test_walls_stress_of_a_users_energy(self) -> None:
        from morphosym.constitutive import neo_hookean

        times = np.array([0.0, 0.5, 3.0])
        assert np.allclose(
            rod.walls_stress(times, neo_hookean(2.0)), rod.walls_stress(times, "neo-hookean", 2.0)
        )

    def test_bad_energies_are_refused(self) -> None:
        from morphosym.constitutive import mooney_rivlin, neo_hookean

        with pytest.raises(ValueError, match="'W'"):
            rod.homeostasis(mooney_rivlin(), 0.1)  # symbolic constants C1, C2
        with pytest.raises(ValueError, match="'W'"):
            rod.homeostasis(-neo_hookean(1.0), 0.1)  # a decreasing law
        with pytest.raises(ValueError, match="'modulus'"):
            rod.walls_stress(1.0, neo_hookean(1.0), 2.0)
        with pytest.raises(ValueError, match="'modulus'"):
            rod.walls_stress(1.0, "hooke")
        with pytest.raises(ValueError, match="'k'"):
            rod.homeostasis(neo_hookean(1.0), 0.1, k=0.0)


def test_walls_stress_of_a_float_energy_is_exactly_zero_at_the_start() -> None:
    from morphosym.constitutive import parse_energy

    assert rod.walls_stress(0.0, parse_energy("0.3*(I1 - 3) + 0.2*(I2 - 3)")) == 0.0


def test_walls_stress_of_a_w_past_its_locking_stretch_is_refused() -> None:
    from morphosym import constitutive

    assert rod.walls_stress(0.5, constitutive.gent(1.0, 20.0)) < 0  # inside Gent's domain: a stress
    with pytest.raises(ValueError, match="outside the domain of W"):
        rod.walls_stress(0.5, constitutive.gent(1.0, 0.3))  # I1 − 3 > Jm: W is not real there
