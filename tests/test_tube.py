"""The growing tube (T.1–T.7): the public API, against independent numerics and the identities."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest
import sympy as sp

from morphosym import chapter, tube
from morphosym.tube import _energy
from morphosym.tube.layers import integrate_layer

CASES = [
    ((1.0, 1.2, 1.0), (1.0, 1.0, 1.0), 1.0, 1.0),  # the inner layer grows in the hoop direction
    ((1.1, 0.9, 1.05), (0.95, 1.1, 1.0), 1.0, 2.5),  # anisotropic, two moduli
    ((1.0, 1.0, 1.0), (1.0, 1.15, 1.0), 1.0, 1.0),  # the outer layer grows
]


@pytest.mark.parametrize(("inner", "outer", "mu_i", "mu_o"), CASES)
def test_closed_forms_agree_with_energy_minimisation(inner, outer, mu_i, mu_o) -> None:
    radii, growth, moduli = (1.0, 1.5, 2.0), (inner, outer), (mu_i, mu_o)
    t = tube.bilayer(*radii, inner, outer, mu_i, mu_o)
    assert t.a == pytest.approx(_energy.inner_radius(radii, growth, moduli), rel=1e-10)
    free = tube.bilayer(*radii, inner, outer, mu_i, mu_o, axial="free")
    a, lam = _energy.free_tube(radii, growth, moduli)
    assert free.a == pytest.approx(a, rel=1e-10) and free.axial_stretch == pytest.approx(lam, rel=1e-10)
    assert abs(free.axial_force()) < 1e-10
    assert t.opening_angle() == pytest.approx(_energy.opening_angle(radii, growth, moduli), rel=1e-10)


@pytest.mark.parametrize(("inner", "outer", "mu_i", "mu_o"), CASES)
def test_stresses_agree_with_the_radial_boundary_value_problem(inner, outer, mu_i, mu_o) -> None:
    # shoot the primitive problem through both layers from the closed form's a: σ_rr(B) must vanish,
    # and the stresses agree at the same material points
    t = tube.bilayer(1.0, 1.5, 2.0, inner, outer, mu_i, mu_o)
    common = {"lambda": 1.0, "kappa": 1.0}
    first = {
        "R0": 1.0,
        "r0": t.a,
        "gamma_r": inner[0],
        "gamma_theta": inner[1],
        "gamma_z": inner[2],
        "mu": mu_i,
    }
    left = integrate_layer(first | common, np.linspace(1.0, 1.5, 6), 0.0)
    second = {
        "R0": 1.5,
        "r0": left["r"][-1],
        "gamma_r": outer[0],
        "gamma_theta": outer[1],
        "gamma_z": outer[2],
    }
    right = integrate_layer(second | {"mu": mu_o} | common, np.linspace(1.5, 2.0, 6), left["sigma_rr"][-1])
    assert right["r"][-1] == pytest.approx(t.b, rel=1e-12)
    assert abs(right["sigma_rr"][-1]) < 1e-11
    for fields in (left, right):
        closed = t.stress(fields["r"][1:-1])
        for key, values in zip(("sigma_rr", "sigma_tt", "sigma_zz"), closed, strict=True):
            assert np.allclose(values, fields[key][1:-1], rtol=1e-10, atol=1e-12), key


def test_uniform_growth_leaves_no_stress() -> None:
    for axial, growth in (("free", (1.2, 1.2, 1.2)), ("plane-strain", (1.3, 1.3, 1.0))):
        t = tube.bilayer(1.0, 1.4, 2.0, growth, growth, 1.0, 3.0, axial=axial)
        for values in t.stress(np.linspace(t.a, t.b, 7)):
            assert np.max(np.abs(values)) < 1e-12
        assert t.a == pytest.approx(1.0 * growth[0] / math.sqrt(t.axial_stretch / growth[2]), rel=1e-12)
        assert abs(t.opening_angle()) < 1e-9


def test_the_residual_hoop_stress_has_no_resultant_and_jumps_at_the_interface() -> None:
    t = tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.2, 1.0), (1.0, 1.0, 1.0))
    from scipy.integrate import quad

    force = quad(lambda x: t.stress(x)[1], t.a, t.h)[0] + quad(lambda x: t.stress(x)[1], t.h, t.b)[0]
    assert abs(force) < 1e-10
    inside, outside = t.stress(t.h)[1], t.stress(t.h * (1 + 1e-13))[1]
    assert t.hoop_jump == pytest.approx(outside - inside, rel=1e-8)
    # growth of the inner layer in the hoop direction: compression inside, tension outside, and the cut
    # ring springs open (Φ > 0)
    assert t.stress(t.a)[1] < 0 < t.stress(t.b)[1] and t.opening_angle() > 0
    opened = t.opened()
    assert abs(opened.stress(opened.b)[0]) < 1e-12 and opened.kappa < 1


def test_an_inner_pressure_inflates_the_tube() -> None:
    t0 = tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.0, 1.0), (1.0, 1.0, 1.0))
    t1 = tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.0, 1.0), (1.0, 1.0, 1.0), pressure=0.2)
    assert t0.a == pytest.approx(1.0, rel=1e-12) and t1.a > 1.0
    assert t1.stress(t1.a)[0] == pytest.approx(-0.2, rel=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"A": 1.5, "H": 1.5}, "A must be < H"),
        ({"H": 2.5}, "H must be < B"),
        ({"A": -1.0}, "A must be a positive"),
        ({"inner": (1.0, 0.0, 1.0)}, "inner must be a triple of positive"),
        ({"outer": (1.0, 1.0)}, "outer must be a triple"),
        ({"mu_inner": 0.0}, "mu_inner must be a positive"),
        ({"mu_outer": float("nan")}, "mu_outer must be a positive"),
        ({"axial": "clamped"}, "axial must be one of plane-strain, free"),
        ({"pressure": "high"}, "pressure must be a finite number"),
    ],
)
def test_bad_input_names_its_parameter(kwargs, message) -> None:
    arguments = {"A": 1.0, "H": 1.5, "B": 2.0, "inner": (1, 1, 1), "outer": (1, 1, 1)} | kwargs
    with pytest.raises(ValueError, match=message):
        tube.bilayer(**arguments)


def test_a_radius_outside_the_wall_is_refused() -> None:
    t = tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.2, 1.0), (1.0, 1.0, 1.0))
    with pytest.raises(ValueError, match="radius must lie in the wall"):
        t.stress(0.5)


def test_buckling_approaches_euler_as_slenderness_squared() -> None:
    from morphosym.tube.buckling import collocation_buckling, euler_strain

    errors = []
    for slenderness in (10.0, 20.0, 40.0, 80.0):
        exact = 1 - tube.euler_buckling(0.5, 1.0, slenderness)
        errors.append(abs(exact / euler_strain(0.5, 1.0, slenderness) - 1))
        # two independent solvers of the incremental problem agree
        assert collocation_buckling(0.5, 1.0, slenderness) == pytest.approx(1 - exact, rel=1e-8)
    ratios = [e0 / e1 for e0, e1 in itertools.pairwise(errors)]
    assert all(3.6 < ratio < 4.4 for ratio in ratios), ratios  # halving B/L quarters the error
    assert errors[-1] < 1e-3
    assert tube.euler_buckling(0.5, 1.0, 30.0, mu=7.0) == pytest.approx(
        tube.euler_buckling(0.5, 1.0, 30.0), rel=1e-10
    )


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((1.0, 1.0, 20.0), "A must be < B"),
        ((0.5, 1.0, 1.5), "L must be > 2B"),
        ((0.5, 1.0, 20.0, -1.0), "mu must"),
    ],
)
def test_buckling_refuses_bad_input(args, message) -> None:
    with pytest.raises(ValueError, match=message):
        tube.euler_buckling(*args)


def test_growth_alters_buckling_and_two_solvers_agree() -> None:
    from morphosym.tube.buckling import euler_strain, grown_buckling

    radii, length = (0.5, 0.75, 1.0), 20.0
    plain = grown_buckling(*radii, (1, 1, 1), (1, 1, 1), length)
    assert plain.stretch == pytest.approx(
        tube.euler_buckling(0.5, 1.0, length), rel=1e-12
    )  # no growth: (T.8)
    ratios = {}
    for which, layers in (("inner", ((1, 1.1, 1), (1, 1, 1))), ("outer", ((1, 1, 1), (1, 1.1, 1)))):
        shooting = grown_buckling(*radii, *layers, length)
        collocation = grown_buckling(*radii, *layers, length, method="collocation")
        assert collocation.stretch == pytest.approx(shooting.stretch, rel=1e-8)
        free = tube.bilayer(*radii, *layers, axial="free")
        ratios[which] = shooting.strain / euler_strain(free.a, free.b, free.axial_stretch * length)
        assert shooting.force < 0  # compression at buckling
    baseline = plain.strain / euler_strain(0.5, 1.0, length)
    # the direction: residual tension outside (inner growth) lowers the critical strain, inside raises it
    assert ratios["inner"] < baseline < ratios["outer"]
    with pytest.raises(ValueError, match="method must be"):
        grown_buckling(*radii, (1, 1, 1), (1, 1, 1), length, method="guess")


def test_with_unequal_moduli_the_direction_holds_against_the_weighted_euler_strain() -> None:
    # µ_inner/µ_outer = 1/2: against the plain Euler strain π²(a² + b²)/(4ℓ²) of the grown shape, hoop
    # growth of the outer layer lowers the ratio as inner growth does (the claim above fails); against
    # the modulus-weighted strain π² Σµ(r₁⁴ − r₀⁴)/(4ℓ² Σµ(r₁² − r₀²)) the direction holds
    from morphosym.tube.buckling import euler_strain, grown_buckling, weighted_euler_strain

    radii, length, moduli = (0.5, 0.75, 1.0), 20.0, (0.5, 1.0)
    plain, weighted = {}, {}
    for which, layers in (
        ("none", ((1, 1, 1), (1, 1, 1))),
        ("inner", ((1, 1.1, 1), (1, 1, 1))),
        ("outer", ((1, 1, 1), (1, 1.1, 1))),
    ):
        result = grown_buckling(*radii, *layers, length, *moduli)
        free = tube.bilayer(*radii, *layers, *moduli, axial="free")
        ell = free.axial_stretch * length
        plain[which] = result.strain / euler_strain(free.a, free.b, ell)
        weighted[which] = result.strain / weighted_euler_strain(free.a, free.h, free.b, ell, *moduli)
    assert weighted["inner"] < weighted["none"] < weighted["outer"]
    assert plain["outer"] < plain["none"] and plain["inner"] < plain["none"]
    # one modulus: the weighted strain is Euler's
    assert weighted_euler_strain(0.5, 0.7, 1.0, 20.0, 2.0, 2.0) == pytest.approx(euler_strain(0.5, 1.0, 20.0))
    with pytest.raises(ValueError, match="0 < a < h < b"):
        weighted_euler_strain(0.5, 1.2, 1.0, 20.0, 1.0, 1.0)


def test_the_printed_layer_formulas_name_c_k_and_are_the_records() -> None:
    import random

    import sympy as sp

    from morphosym import chapter
    from morphosym.tube import _common as c

    G = sp.Function("G")
    pairs = [
        (c.named_radial_stress(), chapter["T.2"].result.rhs),
        (c.named_moment_antiderivative().subs(c.rho_named, c.r), c.moment_antiderivative(c.r)),
        (
            c.named_force_antiderivative().subs(c.rho_named, c.r).replace(G, c.moment_antiderivative),
            c.axial_force_antiderivative(c.r),
        ),
    ]
    draw = random.Random(13)
    for named, record in pairs:
        difference = named.subs(c.NAMED) - record
        for _ in range(3):
            point = {s: draw.uniform(0.6, 1.4) for s in difference.free_symbols}
            assert abs(complex(difference.subs(point))) < 1e-12


def test_the_slender_tube_takes_its_expansion_where_the_3d_root_loses_digits() -> None:
    """The review: L = 1e8 gave 1 − λ = 2.7e-4 against Euler's 3.1e-16, L = 3e3..1e6 raised. Beyond
    L/B = 400 the strain comes from ε_E (1 + c (B/L)² + d (B/L)⁴), c and d fitted on the 3D problem;
    it meets the 3D solve, and tends to Euler's strain as (B/L)²."""
    from morphosym.tube import buckling
    from morphosym.tube.buckling import _critical_strain_3d, critical_strain, euler_strain

    for slenderness in (300.0, 380.0):  # inside the 3D range the expansion and the 3D solve agree
        c, d = buckling._slender_coefficients(0.5)
        x = slenderness**-2
        expansion = euler_strain(0.5, 1.0, slenderness) * (1 + c * x + d * x * x)
        assert expansion == pytest.approx(_critical_strain_3d(0.5, slenderness), rel=1e-6)
    previous, previous_length = None, 1.0
    for slenderness in (1e3, 3e3, 1e4, 1e5, 1e6, 1e7, 1e8):
        strain = critical_strain(0.5, 1.0, slenderness)
        gap = abs(strain / euler_strain(0.5, 1.0, slenderness) - 1)
        assert 0 < strain and gap < 10 / slenderness**2 + 1e-15
        if previous is not None and slenderness <= 1e6:
            assert gap == pytest.approx(previous * (previous_length / slenderness) ** 2, rel=1e-3)
        previous, previous_length = gap, slenderness


def test_buckling_is_free_of_scale_and_modulus() -> None:
    """µ drops out and only the shape matters: µ = 1e300 and radii at 1e-300 give the same λ_cr."""
    reference = tube.euler_buckling(0.5, 1.0, 20.0)
    assert tube.euler_buckling(0.5, 1.0, 20.0, mu=1e300) == reference
    assert tube.euler_buckling(5e-301, 1e-300, 2e-299) == pytest.approx(reference, rel=1e-13)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((1e-9, 1.0, 40.0), "at least 0.001 B"),  # ran past 60 s
        ((0.5, 1.0, 2.01), "buckle as a column"),  # Euler's strain above 0.3
        ((True, 1.0, 20.0), "A must be a positive number"),
        (("0.5", 1.0, 20.0), "A must be a positive number"),
    ],
)
def test_buckling_refuses_what_it_cannot_solve(args, message) -> None:
    with pytest.raises(ValueError, match=message):
        tube.euler_buckling(*args)


def test_grown_buckling_refuses_a_tube_too_short_for_a_column() -> None:
    from morphosym.tube.buckling import grown_buckling

    with pytest.raises(ValueError, match="as a column"):
        grown_buckling(1.0, 1.5, 2.0, (1, 1.5, 1), (1, 1, 1), 4.01)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"A": 1e-300, "H": 1.5e-300, "B": 2e-300}, "A must be a radius from"),
        ({"A": 1e300, "H": 1.5e300, "B": 2e300}, "A must be a radius from"),
        ({"A": True}, "A must be a positive number"),
        ({"H": "1.5"}, "H must be a positive number"),
        ({"mu_outer": True}, "mu_outer must be a positive number"),
        ({"inner": {1.0, 1.2, 1.5}}, "in order"),
        ({"pressure": "0"}, "pressure must be a finite number"),
    ],
)
def test_bilayer_refuses_coerced_or_extreme_inputs(kwargs, message) -> None:
    """The review: radii at 1e-300 raised ZeroDivisionError, at 1e300 OverflowError; True, strings and
    a (reordered) set were accepted."""
    arguments = {"A": 1.0, "H": 1.5, "B": 2.0, "inner": (1.0, 1.2, 1.0), "outer": (1.0, 1.0, 1.0)} | kwargs
    with pytest.raises(ValueError, match=message):
        tube.bilayer(**arguments)


def test_an_opening_angle_is_refused_where_the_moment_has_no_root() -> None:
    """The review: inner hoop growth 2 returned Φ = 6.283092 (κ = 1.5e-5) from a 'root' in float64
    noise, where the moment on the cut has none; now κ is sought in [0.02, 50] and a sign change must
    stand clear of the layers' rounding."""
    with pytest.raises(ValueError, match="no opened configuration"):
        tube.bilayer(1, 1.5, 2, (1, 2, 1), (1, 1, 1)).opening_angle()
    # where there is a root it is still found (its value is held against energy minimisation above)
    angle = tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.2, 1.0), (1.0, 1.0, 1.0)).opening_angle()
    assert 0 < angle < 2 * math.pi


SMALL = [
    ((1.0, "g", 1.0), (1.0, 1.0, 1.0)),
    (("g", "g", 1.0), (1.0, 1.0, 1.0)),
    ((1.0, 1.0, 1.0), (1.0, 1.0, "g")),
]


def _grown(triple, g):
    return tuple(g if v == "g" else v for v in triple)


@pytest.mark.parametrize(("inner", "outer"), SMALL)
@pytest.mark.parametrize("axial", ["plane-strain", "free"])
def test_a_small_growth_mismatch_keeps_its_digits(inner, outer, axial) -> None:
    """The review: the residual stress lost digits as the mismatch ε → 0 (relative error about
    2.5e-16/ε; 9 % in the opening angle at 1e-14). The model is smooth in ε and stress-free at 0, so
    stress/ε and Φ/ε tend to limits: at ε = 1e-10, 1e-12 and 1e-14 they must agree to the O(ε) of
    the expansion, where float64 alone gave 1e-4 to 1e-1."""
    scaled = []
    for e in (1e-10, 1e-12, 1e-14):
        g = 1.0 + e
        eps = g - 1.0  # the mismatch the float input holds exactly
        t = tube.bilayer(1.0, 1.5, 2.0, _grown(inner, g), _grown(outer, g), axial=axial)
        scaled.append([v / eps for v in t.stress(np.array([1.2, 1.6]))[1]] + [t.opening_angle() / eps])
    scaled = np.array(scaled)
    assert np.all(np.abs(scaled[1:] - scaled[0]) <= 1e-8 * np.abs(scaled[0]))


def test_the_precise_path_agrees_with_float64_where_float64_still_holds(monkeypatch) -> None:
    """At ε = 1e-5 float64 keeps about 11 digits: the mpmath path (taken below 1e-3 of the modulus)
    and the float64 path must agree to 1e-9 (one of them altered would not)."""
    import sys

    module = sys.modules["morphosym.tube.bilayer"]
    where = np.array([1.1, 1.45, 1.55, 1.9])
    t = tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.00001, 1.0), (1.0, 1.0, 1.0))
    assert "exact" in t._cache
    monkeypatch.setattr(module, "_SMALL", 0.0)
    f = tube.bilayer(1.0, 1.5, 2.0, (1.0, 1.00001, 1.0), (1.0, 1.0, 1.0))
    assert "exact" not in f._cache
    for exact, rounded in zip(t.stress(where), f.stress(where), strict=True):
        assert np.allclose(exact, rounded, rtol=1e-9, atol=0)
    assert t.opening_angle() == pytest.approx(f.opening_angle(), rel=1e-9)


STRESS_FREE = {
    "R0": 1.0, "r0_over_R0": 1.0, "gamma_r": 1.0, "gamma_theta": 1.0, "gamma_z": 1.0,
    "lambda": 1.0, "kappa": 1.0, "mu": 1.0, "sigma_0": 0.0, "thickness": 1.0,
}  # fmt: skip


@pytest.mark.parametrize("label", ["T.2", "T.3", "T.5", "T.6", "T.7"])
def test_a_stress_free_tube_is_judged_by_the_reference_s_accuracy(label: str) -> None:
    """No growth, no load: every stress and integral vanishes, and the ODE's values are rounding
    noise (1e-16); the check passes on the integration's own absolute accuracy (its atol), and a
    result off by 1e-6 of µ still fails there."""
    d = chapter[label]
    check = d.checks[0]
    assert d.run_check(check, [STRESS_FREE]).passed
    shifted = dataclasses.replace(d, result=sp.Eq(d.result.lhs, d.result.rhs + sp.Rational(1, 10**6)))
    assert not shifted.run_check(check, [STRESS_FREE]).passed


@pytest.mark.slow
def test_wilkes_bessel_condition_is_met_by_both_numerical_solvers() -> None:
    # Wilkes (1955): the closed form of the growth-free tube's buckling condition, in modified Bessel
    # functions; its field satisfies the incremental equations exactly, and its root is T.8's
    import mpmath
    import sympy as sp

    from morphosym.tube import wilkes
    from morphosym.tube.buckling import collocation_buckling

    _, residual = wilkes._system()
    symbols = sorted(residual.free_symbols, key=str)
    at = sp.lambdify(symbols, residual, "mpmath")
    for point in (
        {"r": "1.3", "k": "0.7", "lambda": "0.8", "theta": "0.4", "z": "0.9"},
        {"r": "0.6", "k": "2.1", "lambda": "0.93", "theta": "1.9", "z": "-0.3"},
    ):
        with mpmath.workdps(40):
            values = at(*(mpmath.mpf(point.get(symbol.name, "1")) for symbol in symbols))
            assert max(abs(v) for v in values) < mpmath.mpf(10) ** -30
    for A, B, L in ((0.5, 1.0, 10.0), (0.8, 1.0, 6.0)):
        exact = wilkes.wilkes_buckling(A, B, L)
        assert tube.euler_buckling(A, B, L) == pytest.approx(exact, abs=1e-12)
        assert collocation_buckling(A, B, L) == pytest.approx(exact, abs=1e-10)
        with mpmath.workdps(30):  # a sign change across the root: a simple zero, not a touch
            low, high = (wilkes.wilkes_determinant(exact * (1 + d), A, B, L) for d in (-1e-7, 1e-7))
            assert low * high < 0
