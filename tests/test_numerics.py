"""Right numbers over the whole admissible range, or a clear refusal: never a silent NaN or inf.

Every numeric twin and every public closed-form function is evaluated at parameters drawn
log-uniformly over 1e-100 … 1e100 (signs drawn too where a parameter is any real, within the
range where a parameter is bounded), and compared with the same expression evaluated by SymPy's
``evalf`` at 50 and then 100 digits (the two must agree, so that the reference itself is right).
The twin must agree to 1e-12 relative (to 1e-300 absolute where the true value underflows), or
refuse with a ValueError or OverflowError whose message names a parameter.
"""

from __future__ import annotations

import math
import random
import re

import mpmath
import numpy as np
import pytest
import sympy as sp

from morphosym import chapter, rod, tumour
from morphosym._numeric import Parameter

TWINS = [d.label for d in chapter if d.twin is not None and not isinstance(d.twin.expr, sp.MatrixBase)]
DRAWS = 30


def _draw(p: Parameter, rng: random.Random) -> float:
    low, high = p.lower, p.upper
    if math.isfinite(low) and math.isfinite(high):
        return rng.uniform(low, high)
    magnitude = 10 ** rng.uniform(-100, 100)
    if math.isfinite(low):  # (low, inf): low plus a log-uniform excess
        return low + magnitude if low != 0 else magnitude
    if math.isfinite(high):
        return high - magnitude
    return rng.choice((-1.0, 1.0)) * magnitude


def _reference(expr: sp.Basic, values: dict[sp.Symbol, float]) -> mpmath.mpf | None:
    """The exact value of ``expr`` at the (float) values: mpmath at 60, 150, 400 and 1000 digits
    until two agree to 25 digits (the floats are exact binary numbers, so only the working precision
    limits the answer); None where the expression is not real there."""
    symbols = sorted(values, key=str)
    function = sp.lambdify(symbols, expr, "mpmath")
    previous = None
    for digits in (60, 150, 400, 1000):
        with mpmath.workdps(digits):
            try:
                value = mpmath.mpmathify(function(*(mpmath.mpf(values[s]) for s in symbols)))
            except (ZeroDivisionError, ValueError):
                return None
            if isinstance(value, mpmath.mpc):
                if abs(value.imag) > mpmath.mpf(10) ** -30 * abs(value):
                    return None
                value = value.real
            # two nonzero values that agree settle it; a zero must survive every precision (a value
            # that cancels to zero at 60 digits may not be zero)
            if (
                previous is not None
                and value != 0
                and abs(value - previous) <= mpmath.mpf(10) ** -25 * abs(value)
            ):
                return +value
            previous = value
    return previous


def _judge(call, expected) -> str | None:
    """None when the value is right or the refusal is clear; else what went wrong."""
    try:
        got = call()
    except (ValueError, OverflowError) as error:
        message = str(error)
        if re.search(r"parameter|'\w+'|\w+=", message):
            return None
        return f"refusal that names no parameter: {message}"
    if not isinstance(got, float) or not math.isfinite(got):
        return f"not a finite float: {got!r}"
    if expected is None:
        return f"returned {got!r} where the expression is not real"
    if abs(expected) < mpmath.mpf("1e-300"):
        return None if abs(got) <= 1e-290 else f"{got!r} for an underflowing {mpmath.nstr(expected, 5)}"
    if abs(expected) > 1.7e308:
        return f"{got!r} where the true value {mpmath.nstr(expected, 5)} overflows"
    error = abs(mpmath.mpf(got) - expected) / abs(expected)
    return (
        None
        if error <= 1e-12
        else f"{got!r} against {mpmath.nstr(expected, 17)}: relative {float(error):.2e}"
    )


@pytest.mark.parametrize("label", TWINS)
def test_twin_over_the_admissible_range(label: str) -> None:
    twin = chapter[label].twin
    rng = random.Random(label)
    failures, judged = [], 0
    for _ in range(DRAWS * 4):
        if judged == DRAWS:
            break
        values = {p.name: _draw(p, rng) for p in twin.parameters}
        try:
            twin._arrays(values)  # inadmissible (a constraint): not a sample of the admissible range
        except ValueError:
            continue
        judged += 1
        expected = _reference(twin.expr, {p.symbol: values[p.name] for p in twin.parameters})
        problem = _judge(lambda values=values: twin(**values), expected)
        if problem:
            failures.append(f"{values}: {problem}")
    assert judged >= DRAWS // 3, f"only {judged} admissible draws"
    assert not failures, failures[:3]


def _walls(law: str):
    return lambda t, modulus: rod.walls_stress(t, law, modulus)


# (name, the public function, its record, {argument: the record's symbol}, fixed arguments)
CASES = [
    ("homeostatic_stretch", rod.homeostatic_stretch, "1.21a", {"sigma_star": "sigma_star", "mu": "mu"}, {}),
    ("neo_hookean_stretch", rod.neo_hookean_stretch, "1.2b", {"sigma": "sigma", "mu": "mu"}, {}),
    ("walls_stress hooke", _walls("hooke"), "1.18", {"t": "t", "modulus": "E"}, {}),
    ("walls_stress neo-hookean", _walls("neo-hookean"), "1.19", {"t": "t", "modulus": "mu"}, {}),
    ("tip_length", rod.tip_length, "1.5c", {"t": "t", "L0": "L0", "a": "a", "k": "k"}, {}),
    ("tip_extension_rate", rod.tip_extension_rate, "1.5b", {"a": "a", "k": "k"}, {}),
    (
        "front_1d",
        tumour.front_1d,
        "1.14b",
        {"t": "t", "l0": "l0", "a": "a", "kappa_u0": "kappa"},
        {"u0": 1.0},
    ),
    (
        "crossover_time",
        tumour.crossover_time,
        "1.14a",
        {"l0": "l0", "a": "a", "kappa_u0": "kappa"},
        {"u0": 1.0},
    ),
    ("sphere_critical_radius", tumour.sphere_critical_radius, "1.16b", {"D": "D", "Q": "Q", "Ub": "U_b"}, {}),
    (
        "sphere_necrotic_radius",
        tumour.sphere_necrotic_radius,
        "1.16d",
        {"b": "b", "D": "D", "Q": "Q", "Ub": "U_b"},
        {},
    ),
    (
        "sphere_growth_rate",
        tumour.sphere_growth_rate,
        "1.16f",
        {"b": "b", "k": "k", "D": "D", "Q": "Q", "Ub": "U_b"},
        {},
    ),
]


@pytest.mark.parametrize(("name", "function", "label", "names", "fixed"), CASES, ids=[c[0] for c in CASES])
def test_public_function_over_the_range(name, function, label, names, fixed) -> None:
    twin = chapter[label].twin
    by_name = {p.name: p for p in twin.parameters}
    rng = random.Random(name)
    failures, judged = [], 0
    for _ in range(DRAWS * 4):
        if judged == DRAWS:
            break
        values = {arg: _draw(by_name[symbol], rng) for arg, symbol in names.items()}
        symbols = {by_name[s].symbol: values[a] for a, s in names.items()}
        symbols |= {by_name[s].symbol: v for s, v in fixed.items()}
        try:
            twin._arrays({p.name: symbols[p.symbol] for p in twin.parameters})
        except ValueError:
            continue
        judged += 1
        expected = _reference(twin.expr, symbols)
        problem = _judge(lambda values=values: function(**values), expected)
        if problem:
            failures.append(f"{values}: {problem}")
    assert judged >= DRAWS // 3, f"only {judged} admissible draws"
    assert not failures, failures[:3]


def test_the_rim_keeps_its_digits() -> None:
    # b − ρ for b ≫ b_cr: the public rim against the exact b − ρ of (1.16d) at 60 digits
    d = chapter["1.16d"]
    for ratio in (1.0 + 1e-9, 1.001, 1.5, 30.0, 1e8, 1e60):
        radius = ratio * math.sqrt(6.0)
        exact = {p.symbol: v for p, v in zip(d.parameters, (radius, 1.0, 1.0, 1.0), strict=True)}
        expected = _reference(d.parameters[0].symbol - d.result.rhs, exact)
        got = tumour.sphere_rim_thickness(radius, 1.0, 1.0, 1.0)
        assert abs(mpmath.mpf(got) - expected) <= 1e-13 * abs(expected), (ratio, got, expected)


def test_the_reported_cases() -> None:
    # each was wrong on main: nan, -inf, inf or a lost answer
    assert rod.homeostatic_stretch(1e-120, 1e-120) == pytest.approx(1.324717957244746, rel=1e-14)
    assert rod.neo_hookean_stretch(1e-120, 1e-120) == pytest.approx(1.324717957244746, rel=1e-14)
    assert tumour.crossover_time(1e-200, 1.0, 1.0) == pytest.approx(
        float(mpmath.log((3 - 2 * mpmath.mpf("1e-200") ** 2) / mpmath.mpf("1e-200") ** 2) / 2), rel=1e-14
    )
    assert rod.walls_stress(1e155, "neo-hookean", 1.0) == pytest.approx(-1e155, rel=1e-12)
    assert rod.walls_stress(1e103, "neo-hookean", 1.0) == pytest.approx(-1e103, rel=1e-12)
    with pytest.raises(OverflowError, match="t="):
        rod.walls_stress(1e200, "neo-hookean", 1e200)
    assert np.all(np.isfinite(rod.walls_stress(np.logspace(-100, 100, 50), "hooke", 1.0)))


def test_inverting_a_law_from_a_hint_gives_the_root_without_one() -> None:
    # the stress-law inversion inside ODE right-hand sides starts at the last stretch; near or far,
    # or where the law fails at the hint, the root is the one the unhinted search finds
    import math

    from morphosym._numeric import invert_increasing

    def neo(a):
        return a**2 - 1 / a

    rng = np.random.default_rng(1)
    for stress in rng.uniform(-5.0, 20.0, 40):
        plain = invert_increasing(neo, stress)
        assert neo(plain) == pytest.approx(stress, rel=1e-13, abs=1e-13)
        for hint in (plain * (1 + 1e-9), plain * 0.97, plain * 3.0, 1e-3, 50.0):
            assert invert_increasing(neo, stress, hint) == pytest.approx(plain, rel=4e-15)

    def bounded(a):  # defined only below a lock (a Gent-like limit): raises beyond it
        if a >= 3.0:
            raise ValueError("math domain error")
        return math.log(a) - math.log((3.0 - a) / 2.0)

    def locked(a):  # not finite beyond the lock
        return math.nan if a >= 3.0 else math.log(a) - math.log((3.0 - a) / 2.0)

    def steep(a):
        return math.expm1(5.0 * (a - 1.0))

    for law, stress in ((bounded, 0.3), (locked, 0.3), (steep, 2.0)):
        plain = invert_increasing(law, stress)
        for hint in (3.5, 150.0, 1e-6):  # in the failing region, or far from the root
            assert invert_increasing(law, stress, hint) == pytest.approx(plain, rel=4e-15), (law, hint)
