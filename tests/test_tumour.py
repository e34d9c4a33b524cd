"""Tumour growth (§1.2.3, §1.2.5): one class per result, closed forms against independent numerics.

Each class draws parameters with hypothesis from the sample space of each of its record's checks
and runs the check there (100 examples; 25 or 15 where each example runs a whole simulation);
the result-specific tests add the chapter's claims, the public API and bad input.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from morphosym import chapter, tumour
from morphosym.tumour._nutrient import full_problem, line_nutrient, sphere_nutrient


# --------------------------------------------------------------------------- the 1D tumour
class TestPhase1NutrientProfile:
    def test_refuses_a_front_beyond_the_permeation_length(self) -> None:
        with pytest.raises(ValueError, match="Phase 1 profile holds only for l <= a"):
            chapter["1.9"].twin(s=0.0, l=2.0, a=1.0, u0=1.0)


class TestPhase1FrontSolution:
    def test_says_so_when_used_after_the_crossover(self) -> None:
        with pytest.raises(ValueError, match="holds only until t_cr"):
            chapter["1.11a"].twin(t=10.0, l0=0.5, a=1.0, kappa=1.0, u0=1.0)


class TestPhase1ExponentialGrowth:
    def test_not_exponential_near_the_crossover(self) -> None:
        # the claim holds only for l << a: by the crossover the front lags the exponential by far
        switch = tumour.crossover_time(0.1, 1.0, 1.0)
        assert tumour.front_1d(switch, 0.1, 1.0, 1.0) < 0.7 * 0.1 * math.exp(switch)


class TestPhase2FrontSolution:
    def test_refuses_times_before_the_crossover(self) -> None:
        with pytest.raises(ValueError, match="only after the crossover"):
            chapter["1.14"].twin(t=0.5, t_cr=1.0, a=1.0, kappa=1.0, u0=1.0)


class TestCrossoverTime:
    @pytest.mark.parametrize(
        ("l0", "a", "rate", "match"),
        [
            (1.0, 1.0, 1.0, "'l0' must be less than 'a'"),
            (2.0, 1.0, 1.0, "'l0' must be less than 'a'"),
            (0.5, 1.0, 0.0, "'kappa_u0'"),
            (-0.1, 1.0, 1.0, "'l0'"),
            (0.5, math.nan, 1.0, "'a'"),
        ],
    )
    def test_bad_input(self, l0: float, a: float, rate: float, match: str) -> None:
        with pytest.raises(ValueError, match=match):
            tumour.crossover_time(l0, a, rate)


class TestFrontBothPhases:
    def test_arrays_and_continuity_at_the_crossover(self) -> None:
        switch = tumour.crossover_time(0.3, 2.0, 0.7)
        times = np.array([0.0, np.nextafter(switch, 0), switch, np.nextafter(switch, 2 * switch), 2 * switch])
        front = tumour.front_1d(times, 0.3, 2.0, 0.7)
        assert front.shape == times.shape and front[0] == pytest.approx(0.3)
        assert front[1] == pytest.approx(2.0, rel=1e-12) and front[3] == pytest.approx(2.0, rel=1e-12)
        assert np.all(np.diff(front) > -1e-15)
        # l0 may be an array too, broadcast against t
        assert tumour.front_1d(1.0, np.array([0.1, 0.2]), 1.0, 1.0).shape == (2,)

    def test_refuses_a_start_in_phase_2(self) -> None:
        with pytest.raises(ValueError, match="'l0' must be less than 'a'"):
            tumour.front_1d(1.0, 1.5, 1.0, 1.0)
        with pytest.raises(ValueError, match="'t'"):
            tumour.front_1d(-1.0, 0.5, 1.0, 1.0)


class TestTimescaleSeparation:
    """The full problem (1.8) tends to the quasi-static closed form as ε = κu0a²/D → 0."""

    def test_error_falls_with_the_timescale_ratio(self) -> None:
        rows = tumour.timescale_study()
        ratios = [ratio for ratio, _ in rows]
        errors = [error for _, error in rows]
        assert ratios == sorted(ratios, reverse=True)
        assert errors == sorted(errors, reverse=True), rows
        # first order in ε: the error is a fixed small multiple of ε, and falls tenfold per decade
        assert all(error < 0.25 * ratio for ratio, error in rows), rows
        assert errors[0] / errors[2] > 5, rows

    @pytest.mark.slow
    def test_finer_mesh_and_smaller_ratio(self) -> None:
        # 100 cells: errors 1.2e-3 and 1.9e-4 (42 s); 200 cells gave the same verdict in 310 s
        rows = tumour.timescale_study(ratios=(0.01, 0.001), cells=100)
        assert rows[1][1] < rows[0][1] / 3 and rows[1][1] < 5e-4, rows

    def test_full_problem_conserves_the_front_ordering(self) -> None:
        times = np.linspace(0.0, 1.0, 5)
        slow = full_problem(0.5, 0.1, 1.0, times, cells=40)
        assert np.all(np.diff(slow.front) > 0) and slow.front[0] == pytest.approx(0.5)


class TestNumericNutrient:
    """The independent solvers themselves: phase decided by the sign of u(0), bad domains refused."""

    def test_line_phase_switches_at_the_permeation_length(self) -> None:
        assert line_nutrient(0.99, 1.0, 2.0, 1.0).phase == 1
        assert line_nutrient(1.01, 1.0, 2.0, 1.0).phase == 2
        with pytest.raises(ValueError, match="no necrotic core"):
            line_nutrient(0.5, 1.0, 2.0, 1.0, phase=2)

    def test_sphere_phase_switches_at_the_critical_radius(self) -> None:
        critical = tumour.sphere_critical_radius(1.0, 1.0, 1.0)
        assert sphere_nutrient(0.99 * critical, 1.0, 1.0, 1.0).phase == 1
        assert sphere_nutrient(1.01 * critical, 1.0, 1.0, 1.0).phase == 2


# --------------------------------------------------------------------------- the sphere
class TestSphereProfileSmall:
    def test_refuses_a_ball_larger_than_critical(self) -> None:
        with pytest.raises(ValueError, match="b <= b_cr"):
            chapter["1.16a"].twin(r=0.0, b=3.0, D=1.0, Q=1.0, U_b=1.0)


class TestCriticalRadius:
    @pytest.mark.parametrize("bad", [{"Q": 0.0}, {"Q": -1.0}, {"D": math.inf}, {"Ub": "x"}])
    def test_bad_input(self, bad: dict) -> None:
        params = {"D": 1.0, "Q": 1.0, "Ub": 1.0, **bad}
        with pytest.raises(ValueError, match="parameter"):
            tumour.sphere_critical_radius(**params)


class TestNecroticRadius:
    def test_refuses_a_ball_without_a_core(self) -> None:
        with pytest.raises(ValueError, match="only for b > b_cr"):
            tumour.sphere_necrotic_radius(2.0, 1.0, 1.0, 1.0)

    def test_rim_falls_monotonically_from_b_cr_to_the_1d_length(self) -> None:
        critical = tumour.sphere_critical_radius(1.0, 1.0, 1.0)
        radii = critical * np.geomspace(1.0 + 1e-9, 1e3, 60)
        rims = radii - tumour.sphere_necrotic_radius(radii, 1.0, 1.0, 1.0)
        assert rims[0] == pytest.approx(critical, rel=1e-3)
        assert np.all(np.diff(rims) < 0)
        assert rims[-1] > critical / math.sqrt(3) and rims[-1] == pytest.approx(
            critical / math.sqrt(3), rel=1e-3
        )


class TestSphereGrowthLaw:
    def test_continuous_at_the_critical_radius(self) -> None:
        critical = tumour.sphere_critical_radius(1.0, 1.0, 1.0)
        below = tumour.sphere_growth_rate(critical, 1.0, 1.0, 1.0, 1.0)
        above = tumour.sphere_growth_rate(critical * (1 + 1e-12), 1.0, 1.0, 1.0, 1.0)
        assert below == pytest.approx(critical / 3, rel=1e-12) and above == pytest.approx(below, rel=1e-8)


class TestSphereLinearGrowth:
    def test_speed_approaches_the_limit_from_above(self) -> None:
        limit = chapter["1.16h"].twin(k=1.0, D=1.0, Q=1.0, U_b=1.0)
        rates = tumour.sphere_growth_rate(np.array([3.0, 30.0, 300.0]), 1.0, 1.0, 1.0, 1.0)
        assert np.all(rates > limit) and np.all(np.diff(rates) < 0)


# --------------------------------------------------------------------------- the layered tumour
class TestLayeredAsymptote:
    def test_fig_1_5_value(self) -> None:
        # α_h(σ*) for µ = −σ* solves α³ + 3α − 1 = 0 (the neo-Hookean law at n = −1), by numpy roots
        roots = np.roots([1.0, 0.0, 3.0, -1.0])
        healthy = float(roots[np.isreal(roots)].real[0])
        assert tumour.layered().l_inf == pytest.approx(3.0 - healthy * 2.5, rel=1e-13)


class TestLayered:
    """``layered()`` against the dimensional model built from (1.22), rescaled by (1.23)."""

    @settings(max_examples=15)
    @given(
        lengths=st.tuples(st.floats(0.2, 0.9), st.floats(1.0, 3.0)),
        moduli=st.tuples(st.floats(0.5, 2.0), st.floats(0.5, 2.0), st.floats(0.5, 2.0)),
    )
    def test_matches_the_dimensional_model(self, lengths: tuple, moduli: tuple) -> None:
        start, healthy = lengths
        materials = dict(zip("nth", (tumour.neo_hookean_material(m) for m in moduli), strict=True))
        solution = tumour.layered(d=start + healthy, Lh=healthy, t_end=30.0, materials=materials)
        times = np.linspace(0.0, 30.0, 7)
        sample = {**tumour._walls_model._DIMENSIONAL, "d": start + healthy, "Lh": healthy, "L0": start}
        sample.update(zip(("mu_n", "mu_t", "mu_h"), moduli, strict=True))
        stress, front = tumour._walls_model._dimensional_model(sample, times)
        assert np.max(np.abs(solution.n(times) - stress)) < 1e-8
        assert np.max(np.abs(solution.l(times) / front - 1)) < 1e-8

    def test_fig_1_5_defaults(self) -> None:
        solution = tumour.layered()
        assert (solution.d, solution.Lh, solution.L0, solution.t_end) == (3.0, 2.5, 0.5, 100.0)
        assert solution.n(0.0) == pytest.approx(0.0, abs=1e-14)  # a stress-free start
        assert solution.l(solution.t_switch) == pytest.approx(1.0, rel=1e-9)
        late = solution.n(np.array([50.0, 100.0]))
        assert -1 < late[1] < late[0] < 0 and solution.n(100.0) > -1
        assert solution.l_inf - solution.l(100.0) < 0.02

    def test_never_reaching_phase_2(self) -> None:
        # a close wall: the tumour stops growing before its front reaches the permeation length
        solution = tumour.layered(d=1.2, Lh=0.8, t_end=50.0)
        assert solution.t_switch == math.inf and solution.l(50.0) < 1.0

    @pytest.mark.parametrize(
        ("kwargs", "match"),
        [
            ({"d": -1.0}, "'d'"),
            ({"d": 2.0, "Lh": 2.5}, "'d'"),
            ({"d": 1.0, "Lh": 0.5, "L0": 1.5}, "'d'"),
            ({"d": 3.0, "Lh": 2.5, "L0": 4.0}, "'d'"),
            (
                {"d": 1.0, "Lh": 0.9, "L0": 0.5, "materials": dict.fromkeys("nth", lambda x: 1 + x / 10)},
                "homeostatic stress",
            ),
            ({"d": 4.0, "Lh": 2.0, "L0": 1.5}, "permeation length"),
            ({"t_end": math.nan}, "'t_end'"),
            ({"materials": {"n": lambda x: 1.0}}, "'materials'"),
            (
                {"materials": {"n": lambda x: 1.0, "t": lambda x: 1.0 + x / 4, "h": lambda x: 1.0 + x / 4}},
                "not monotone",
            ),
            (
                {"materials": {"n": lambda x: 2 + np.sin(4 * x), "t": lambda x: 2 + x, "h": lambda x: 2 + x}},
                "not monotone",
            ),
        ],
    )
    def test_bad_input(self, kwargs: dict, match: str) -> None:
        with pytest.raises(ValueError, match=match):
            tumour.layered(**kwargs)

    def test_times_outside_the_solution_are_refused(self) -> None:
        solution = tumour.layered(t_end=5.0)
        with pytest.raises(ValueError, match="time in"):
            solution.l(6.0)


def test_the_printed_growth_law_of_the_sphere_names_b_cr_and_rho_and_is_the_result() -> None:
    import sympy as sp

    from morphosym.symbols import D, Q, U_b, b, b_cr, k, rho
    from morphosym.tumour import sphere

    d = chapter["1.16f"]
    named = sphere._RATE_NAMED.subs(rho, sphere._RHO_NAMED).subs(b_cr, sp.sqrt(6 * D * U_b / Q))
    for values in ({b: 0.7, D: 1.1, Q: 0.9, U_b: 1.3, k: 0.8}, {b: 7.5, D: 0.6, Q: 1.4, U_b: 0.7, k: 1.9}):
        assert abs(complex(named.subs(values)) - complex(d.result.rhs.subs(values))) < 1e-12
    assert "b_{\\mathrm{cr}}" in d.display and "\\rho &=" in d.display
