"""Mucosal folding of the growing bilayer tube (§1.4.4): two solvers, and the limits from the literature."""

from __future__ import annotations

import math

import numpy as np
import pytest

from morphosym.tube.wrinkling import biot_condition, biot_stretch, folding


@pytest.mark.parametrize(
    ("radii", "growth", "moduli", "face", "n"),
    [
        ((1.0, 1.2, 2.0), "isotropic", (1.0, 1.0), "fixed", 7),
        ((1.0, 1.2, 2.0), "isotropic", (0.1, 1.0), "free", 8),
        ((1.0, 1.3, 2.0), "hoop", (0.5, 1.0), "fixed", 5),
    ],
)
def test_the_two_solvers_agree(radii, growth, moduli, face, n) -> None:
    # compound matrix (ODE integration) and Chebyshev collocation share only the derived system
    args = {"growth": growth, "mu_inner": moduli[0], "mu_outer": moduli[1], "outer_face": face}
    by_collocation = folding(*radii, **args, method="collocation").critical(n)
    by_compound = folding(*radii, **args, method="compound").critical(n)
    assert math.isfinite(by_collocation) and by_collocation > 1.0
    assert by_collocation == pytest.approx(by_compound, abs=1e-9)


def test_biot_condition_is_the_half_space_cubic() -> None:
    lam = next(iter(biot_condition().free_symbols))
    assert biot_condition() - (lam**3 + lam**2 + lam - 1) == 0
    # Biot (1963): a compressed neo-Hookean half-space wrinkles at the stretch 0.5437
    assert biot_stretch() == pytest.approx(0.5437, abs=5e-5)


@pytest.mark.slow
def test_many_folds_approach_biot_at_the_inner_face() -> None:
    # a mode of many folds lives in a boundary layer at the inner face, whose local state is a
    # compressed half-space: the face's hoop stretch at onset tends to Biot's from above
    f = folding(1.0, 1.2, 2.0, outer_face="fixed")
    stretches = [f.surface_stretch(n) for n in (32, 64, 128)]
    assert stretches[0] > stretches[1] > stretches[2] > biot_stretch()
    # the approach is algebraic in 1/n: the extrapolation from the last three lands on Biot's
    d1, d2 = stretches[0] - stretches[1], stretches[1] - stretches[2]
    limit = stretches[2] - d2 * d2 / (d1 - d2)
    assert limit == pytest.approx(biot_stretch(), abs=3e-3)
    assert abs(limit - biot_stretch()) < abs(stretches[2] - biot_stretch())


@pytest.mark.slow
def test_a_thin_stiff_mucosa_wrinkles_like_a_film_on_a_substrate() -> None:
    # a film of modulus µ_f, thickness h on a deep substrate µ_s (both incompressible, plane strain)
    # wrinkles at the strain (3µ_s/µ_f)^(2/3)/4 with the wavelength 2πh (µ_f/(3µ_s))^(1/3)
    # (Allen 1969; Chen & Hutchinson 2004): the tube's inner face a ≈ A carries 2πA/wavelength folds
    ratio, h = 100.0, 0.01
    f = folding(1.0, 1.0 + h, 2.0, mu_inner=ratio, mu_outer=1.0, outer_face="fixed", modes=range(26, 37))
    strain = 1.0 - f.surface_stretch(f.mode)
    assert strain == pytest.approx(0.25 * (3.0 / ratio) ** (2.0 / 3.0), rel=0.01)
    folds = 1.0 / (h * (ratio / 3.0) ** (1.0 / 3.0))
    assert abs(f.mode - folds) < 2.0


def test_a_thin_soft_mucosa_wrinkles_at_a_short_wavelength_near_biot() -> None:
    # the third limit: a thin soft mucosa on a stiffer outer layer folds at a wavelength of
    # the order of its own thickness, its face at onset close to Biot's half-space stretch (the
    # stiff layer below holds the long waves back; the short ones see a half-space)
    h = 0.05
    f = folding(1.0, 1.0 + h, 2.0, mu_inner=0.05, outer_face="fixed", modes=range(20, 201, 10))
    wavelength = 2 * math.pi / f.mode
    assert 1.0 < wavelength / h < 3.0
    assert f.surface_stretch(f.mode) == pytest.approx(biot_stretch(), rel=0.02)
    assert f.surface_stretch(f.mode) > biot_stretch()
    # against a stiff mucosa of the same thickness, many more folds
    stiff = folding(1.0, 1.0 + h, 2.0, mu_inner=20.0, outer_face="fixed", modes=range(2, 41))
    assert f.mode > 4 * stiff.mode


def test_the_growth_free_tube_is_stable() -> None:
    f = folding(1.0, 1.2, 2.0, outer_face="fixed", modes=range(2, 6))
    assert all(g > 1.05 for g in f.curve().values())
    assert f.mode == min(f.curve(), key=f.curve().get)
    assert f.growth == min(f.curve().values())


@pytest.mark.slow
def test_thinner_and_softer_mucosa_more_folds() -> None:
    # the literature's trend (Li et al. 2011; Moulton & Goriely 2011): the thinner and the softer
    # the mucosa, the more folds
    thin = folding(1.0, 1.1, 2.0, outer_face="fixed", modes=range(2, 16)).mode
    thick = folding(1.0, 1.4, 2.0, outer_face="fixed", modes=range(2, 16)).mode
    assert thin > thick
    soft = folding(1.0, 1.2, 2.0, mu_inner=0.3, outer_face="fixed", modes=range(2, 25)).mode
    stiff = folding(1.0, 1.2, 2.0, mu_inner=3.0, outer_face="fixed", modes=range(2, 16)).mode
    assert soft > stiff


@pytest.mark.parametrize(
    ("kwargs", "named"),
    [
        ({"A": 1.0, "H": 0.9, "B": 2.0}, "0 < A < H < B"),
        ({"A": -1.0, "H": 1.2, "B": 2.0}, "A"),
        ({"A": 1.0, "H": 1.2, "B": 2.0, "growth": "radial"}, "growth"),
        ({"A": 1.0, "H": 1.2, "B": 2.0, "outer_face": "clamped"}, "outer_face"),
        ({"A": 1.0, "H": 1.2, "B": 2.0, "mu_inner": 0.0}, "mu_inner"),
        ({"A": 1.0, "H": 1.2, "B": 2.0, "mu_outer": math.nan}, "mu_outer"),
        ({"A": 1.0, "H": 1.2, "B": 2.0, "modes": [1, 2]}, "modes"),
        ({"A": 1.0, "H": 1.2, "B": 2.0, "modes": []}, "modes"),
        ({"A": 1.0, "H": 1.2, "B": 2.0, "modes": [2, 201]}, "modes must be integers from 2 to 200"),
        ({"A": 1.0, "H": 1.2, "B": 2.0, "method": "shooting"}, "method"),
        ({"A": 1.0, "H": 1.2, "B": 2.0, "outer_growth": (1.0, -1.0, 1.0)}, "outer_growth"),
    ],
)
def test_bad_input_is_named(kwargs, named) -> None:
    with pytest.raises(ValueError, match=named):
        folding(**kwargs)


def test_a_mode_below_two_is_refused() -> None:
    f = folding(1.0, 1.2, 2.0)
    for n in (1, 0, 2.5, True, 201):
        with pytest.raises(ValueError, match="n must be an integer >= 2 and <= 200"):
            f.critical(n)


def test_a_stable_tube_says_so() -> None:
    # a stiff mucosa inside a free soft submucosa only expands it: no mode within the growth scanned
    f = folding(1.0, 1.2, 2.0, mu_inner=10.0, outer_face="free", modes=(4,))
    assert f.critical(4) == math.inf
    with pytest.raises(ValueError, match="no mode"):
        _ = f.mode


def test_an_error_that_is_not_the_end_of_the_base_state_is_not_read_as_one(monkeypatch) -> None:
    # the scan stops where the base state ends (StateEnds: the bore closes, W's domain ends) and
    # reports no fold; any other error inside the condition must reach the caller, not become inf
    from morphosym.tube import _plane
    from morphosym.tube._common import StateEnds

    def broken(*args, **kwargs):
        raise ValueError("a fault inside the solver")

    monkeypatch.setattr(_plane, "collocation_determinant", broken)
    with pytest.raises(ValueError, match="a fault inside the solver"):
        folding(1.0, 1.1, 2.0, outer_face="fixed", modes=(6,)).critical(6)

    def ends(*args, **kwargs):
        raise StateEnds("the bore closes")

    monkeypatch.setattr(_plane, "collocation_determinant", ends)
    assert folding(1.0, 1.1, 2.0, outer_face="fixed", modes=(6,)).critical(6) == math.inf


@pytest.mark.parametrize("face", ["free", "fixed"])
def test_the_supplied_derivatives_are_the_derivatives(face) -> None:
    # the moduli's and p̄'s r-derivatives in the coefficients against a central difference of the
    # supplied values (a sign slip in p̄' moves g_cr at moderate n but not the local limits above)
    from morphosym.tube.wrinkling import _base

    f = folding(1.0, 1.2, 2.0, mu_inner=0.5, outer_face=face)
    layers, _ = _base(f, 1.3)
    for layer in layers:
        for r in np.linspace(layer.inner, layer.outer, 7)[1:-1]:
            h = 1e-5 * r
            up, down = np.array(layer.coefficients(r + h)), np.array(layer.coefficients(r - h))
            difference = (up - down) / (2 * h)
            supplied = np.array(layer.coefficients(r))
            for value, derivative in ((0, 7), (2, 8), (3, 9), (5, 10), (6, 11)):
                assert supplied[derivative] == pytest.approx(difference[value], rel=1e-6, abs=1e-8)


@pytest.mark.slow
def test_felupe_onset_converges_to_the_closed_analysis() -> None:
    # the grown quarter ring on felupe (mixed u, p, J̄; nearly incompressible): the growth at which its
    # condensed tangent first loses definiteness, on two meshes, against g_cr of the even modes
    from morphosym.fe import folding_onset

    closed = folding(1.0, 1.2, 2.0, outer_face="fixed", modes=range(2, 21, 2))
    coarse, fine = (
        folding_onset(1.0, 1.2, 2.0, outer_face="fixed", radial=r, angular=3 * r, tolerance=1e-8)
        for r in (8, 16)
    )
    assert coarse.mode == fine.mode == closed.mode == 6
    errors = [abs(onset.growth - closed.growth) for onset in (coarse, fine)]
    assert errors[1] < 4e-3 * closed.growth
    order = math.log(errors[0] / errors[1]) / math.log(coarse.size / fine.size)
    assert order > 1.0  # the FE onset converges to the closed analysis (Q1/P0: about h²)
    assert fine.spectrum[6] > 0.95


def test_a_close_pair_of_roots_between_two_steps_of_the_scan_is_found(monkeypatch) -> None:
    # a condition with two roots 0.006 apart, both between the scan's points 1.50 and 1.55: its sign
    # is the same at every scan point, and only the search at the local minimum of its size finds it
    from morphosym.tube import wrinkling

    def parts(f, g, n, points=None):  # the same condition at both levels of the scan
        value = (g - 1.502) * (g - 1.508)
        return float(np.sign(value)), math.log(abs(value)) if value else -math.inf

    monkeypatch.setattr(wrinkling, "_parts", parts)
    tube = folding(1.0, 1.2, 2.0, modes=[5])
    assert tube.critical(5) == pytest.approx(1.502, abs=1e-12)


@pytest.mark.parametrize(
    ("fine_roots", "coarse_roots", "first"),
    [
        ((1.5021,), (1.5021 + 1e-9,), 1.5021),  # the scan's root close: the tightest bracket
        ((1.5021,), (1.5021 + 3e-4,), 1.5021),  # further off: a wider bracket
        ((1.5021,), (1.63,), 1.5021),  # far off: the fine level scans itself
        ((1.2, 1.5021), (1.5021,), 1.2),  # a fine root the coarse scan misses: found by the fine scan
    ],
)
def test_the_answer_is_always_the_fine_conditions_first_root(monkeypatch, fine_roots, coarse_roots, first):
    # the scan runs on a coarse collocation and only seeds the fine level's bracket: whatever the coarse
    # condition says, the root returned is the fine condition's first
    from morphosym.tube import wrinkling

    def parts(f, g, n, points=None):
        value = math.prod(g - root for root in (fine_roots if points is None else coarse_roots))
        return float(np.sign(value)), math.log(abs(value)) if value else -math.inf

    monkeypatch.setattr(wrinkling, "_parts", parts)
    assert folding(1.0, 1.2, 2.0, modes=[5]).critical(5) == pytest.approx(first, abs=1e-12)


def test_the_descent_finds_the_pattern_every_mode_gives() -> None:
    # the phase diagram's cheap n_cr (a walk to the lower neighbour) against the minimum over all modes
    tube = folding(1.0, 1.12, 2.0, outer_face="fixed", modes=range(2, 31))
    assert tube.descend(25) == tube.descend(3) == tube.mode
    with pytest.raises(ValueError, match="start must be one of the modes"):
        tube.descend(40)


def test_felupe_ring_folds_past_the_closed_onset_and_not_before() -> None:
    # a thin stiff mucosa grown on felupe with a cos nΘ imperfection, n the closed analysis' pattern:
    # the folds stay small below g_cr (the imperfection's response) and grow past it
    import numpy as np

    from morphosym.fe import folded_ring

    ring = folded_ring(1.0, 1.06, 2.0, radial=8, angular=72, increments=12, beyond=1.1)
    assert ring.mode == folding(1.0, 1.06, 2.0, mu_inner=10.0, outer_face="fixed", modes=range(2, 61, 2)).mode
    # the FE inner face itself folds in that mode: its current radius' cos nΘ content, by quadrature
    face = np.isclose(np.hypot(*ring.points.T), 1.0)
    theta = np.arctan2(ring.points[face, 1], ring.points[face, 0])
    order = np.argsort(theta)
    radius = np.hypot(*(ring.points[face] + ring.displacement[face]).T)[order]
    theta = theta[order]
    content = {
        n: abs(np.trapezoid((radius - radius.mean()) * np.cos(n * theta), theta)) for n in range(2, 41, 2)
    }
    assert max(content, key=content.get) == ring.mode
    ratio = np.asarray(ring.growths) / ring.critical
    amplitude = np.asarray(ring.amplitudes)
    assert amplitude[ratio < 0.96].max() < 0.01  # below the onset: a small response
    assert amplitude[ratio > 1.04].min() > 0.5  # past it: folds half the mucosa's thickness deep
    assert np.all(np.diff(amplitude) > 0)
    # the mucosa is compressed along the folds, and carries the largest hoop stress
    centre = np.hypot(*ring.points[ring.cells].mean(axis=1).T)
    assert ring.hoop_stress[centre < 1.06].min() < 0
    assert np.abs(ring.hoop_stress[centre > 1.06]).max() < np.abs(ring.hoop_stress[centre < 1.06]).max()


@pytest.mark.parametrize(
    ("keyword", "value", "message"),
    [
        ("beyond", 0.9, "beyond must be in"),
        ("imperfection", 0.0, "imperfection must be in"),
        ("increments", 2, "increments"),
    ],
)
def test_folded_ring_refuses_bad_input(keyword, value, message) -> None:
    from morphosym.fe import folded_ring

    with pytest.raises(ValueError, match=message):
        folded_ring(1.0, 1.06, 2.0, **{keyword: value})


def test_the_stroh_matrix_carries_an_exact_elastic_field() -> None:
    # T.12's G at rest (neo-Hookean, b_r = b_θ = 1, p̄ = µ = 1) against a field of plane incompressible
    # elasticity built here from its stream function ψ = r^(n+2) sin nθ (biharmonic), its pressure
    # fixed by the radial equilibrium; the tractions from the stress law ṡ = ∇u + ∇uᵀ − ṗ 1
    import sympy as sp

    from morphosym.tube.stroh import stroh_matrix

    r, th, c = sp.symbols("r theta c", positive=True)
    n = 3
    psi = r ** (n + 2) * sp.sin(n * th)
    ur, ut = sp.diff(psi, th) / r, -sp.diff(psi, r)
    p = c * r**n * sp.cos(n * th)
    srr = 2 * sp.diff(ur, r) - p
    stt = 2 * (sp.diff(ut, th) + ur) / r - p
    srt = sp.diff(ut, r) + (sp.diff(ur, th) - ut) / r
    radial = sp.diff(srr, r) + sp.diff(srt, th) / r + (srr - stt) / r
    (value,) = sp.solve(sp.simplify(radial / sp.cos(n * th)), c)
    hoop = sp.diff(srt, r) + sp.diff(stt, th) / r + 2 * srt / r
    assert sp.simplify(hoop.subs(c, value)) == 0  # the field is in equilibrium
    assert sp.simplify(sp.diff(ur, r) + (sp.diff(ut, th) + ur) / r) == 0  # and incompressible
    at = {th: sp.Rational(1, 5)}
    eta = sp.Matrix(
        [
            (ur / sp.cos(n * th)).subs(at),
            (ut / sp.sin(n * th)).subs(at),
            (r * srr.subs(c, value) / sp.cos(n * th)).subs(at),
            (r * srt / sp.sin(n * th)).subs(at),
        ]
    ).applyfunc(sp.simplify)
    G = stroh_matrix(n, moduli=(1, 1, 0, 1, 1, 0), pbar=1)
    for radius in (0.7, 1.3, 2.1):
        lhs = np.array((r * eta.diff(r)).subs(r, radius), dtype=float).ravel()
        rhs = G @ np.array(eta.subs(r, radius), dtype=float).ravel()
        assert np.allclose(lhs, rhs, rtol=1e-13, atol=1e-13 * np.abs(rhs).max())


@pytest.mark.parametrize(
    ("args", "named"),
    [
        ((4, (1, 1, 0, 1, 1), 1), "moduli must be six"),
        ((4, (1, 1, 0, 0, 1, 0), 1), "A_1212 must be > 0"),
        ((0, (1, 1, 0, 1, 1, 0), 1), "n must be a number > 0"),
        ((4, (1, 1, 0, 1, 1, 0), float("nan")), "pbar must be a finite number"),
    ],
)
def test_the_stroh_matrix_refuses_bad_input(args, named) -> None:
    from morphosym.tube.stroh import stroh_matrix

    with pytest.raises(ValueError, match=named):
        stroh_matrix(*args)


def test_the_stroh_records_compact_forms_say_what_its_steps_say() -> None:
    # the documents show steps 28-33 of T.12 with Θ and Ξ for the amplitudes of ṡ_θθ and ṡ_θr (steps
    # 26, 27); displays are not checked by the verifier, so here: each is its step with them put back
    import sympy as sp

    from morphosym import chapter
    from morphosym.tube._common import n_fold, theta_polar

    steps = chapter["T.12"].steps
    theta, xi = sp.Symbol("Theta"), sp.Symbol("Xi")
    back = {
        theta: steps[25].relation.rhs / sp.cos(n_fold * theta_polar),
        xi: steps[26].relation.rhs / sp.sin(n_fold * theta_polar),
    }
    compact = [
        s for s in steps if isinstance(s.display, sp.Equality) and s.display.free_symbols & {theta, xi}
    ]
    assert len(compact) == 6
    for step in compact:
        for shown, checked in zip(step.display.args, step.relation.args, strict=True):
            assert sp.expand(shown.xreplace(back) - checked) == 0


def test_the_stroh_records_premises_are_the_field_equations_of_t8_and_the_folding_solver() -> None:
    # T.12 writes its premises out (stress law, equilibrium) for the reader; the 3D system of T.8
    # and the folding solver's plane system build theirs by `_increments`. The same equations: here
    # the shared builder, fed T.12's fields and moduli, gives T.12's premises 5-10 term for term
    import sympy as sp

    from morphosym import chapter
    from morphosym.symbols import r
    from morphosym.tube import _common as c
    from morphosym.tube import _increments

    th, z = c.theta_polar, sp.Symbol("z", real=True)
    a1, a2, a3, a4, a5, a6 = (f(r) for f in c.A_moduli)
    moduli = dict(
        zip(
            ("A_rrrr", "A_tttt", "A_rrtt", "A_rtrt", "A_trtr", "A_rttr"),
            (a1, a2, a3, a4, a5, a6),
            strict=True,
        )
    )
    fields = {"r": c.u_r_field(r, th), "t": c.u_t_field(r, th)}
    grad = _increments.gradient(fields, r, th, z)
    plane = (("r", "r"), ("t", "t"), ("r", "t"), ("t", "r"))
    stress = _increments.nominal_stress(grad, moduli, c.pbar_of(r), c.pdot_field(r, th), plane)
    named = (c.s_rr_field, c.s_tt_field, c.s_rt_field, c.s_tr_field)
    div = _increments.divergence(dict(zip(plane, (f(r, th) for f in named), strict=True)), r, th, z)
    steps = chapter["T.12"].steps
    shared = [
        *(sp.Eq(f(r, th), stress[k]) for f, k in zip(named, plane, strict=True)),
        sp.Eq(div["r"], 0),
        sp.Eq(div["t"], 0),
    ]
    for step, equation in zip(steps[4:10], shared, strict=True):
        assert step.premise
        assert sp.expand(step.relation.lhs - equation.lhs) == 0
        assert sp.expand(step.relation.rhs - equation.rhs) == 0
    # and a wrong builder would be seen: the stress law without p̄ differs from premise 5
    wrong = _increments.nominal_stress(grad, moduli, 0, c.pdot_field(r, th), plane)
    assert sp.expand(steps[4].relation.rhs - wrong[("r", "r")]) != 0


def test_t8s_three_dimensional_system_at_k_zero_is_the_folding_solvers_plane_system_at_n_one() -> None:
    # T.8's y' = M y (mode 1, axial wavenumber k, y = U, V, W, V', W', Q) and the folding solver's
    # plane system (mode n, y = U, V, V', Q) are two specialisations of one set of field equations;
    # at k = 0 the first's (U, V, V', Q) block is the second's at n = 1, and the W coupling goes as k²
    from morphosym.tube import _plane, incremental

    m3, t3, _ = incremental.stroh_system()
    m2, t2, _ = _plane.plane_system()
    rng = np.random.default_rng(20261222)
    block = np.ix_([0, 1, 3, 5], [0, 1, 3, 5])
    for _ in range(5):
        c3 = dict(
            zip(incremental.COEFFICIENTS, rng.uniform(0.3, 2.0, len(incremental.COEFFICIENTS)), strict=True)
        )
        c2 = (
            [c3[n] for n in _plane.MODULI]
            + [c3["pbar"]]
            + [c3[f"d{n}"] for n in _plane.RATES]
            + [c3["dpbar"]]
        )
        r = rng.uniform(0.5, 2.0)
        plane = np.asarray(m2(r, 1, *c2), dtype=float)
        assert np.allclose(
            np.asarray(m3(r, 0.0, *c3.values()), dtype=float)[block], plane, rtol=0, atol=1e-13
        )
        far = np.abs(np.asarray(m3(r, 1e-3, *c3.values()), dtype=float)[block] - plane).max()
        assert 1e-9 < far < 1e-4  # of order k²: the 3D terms are there, and vanish with k
        faces = np.asarray(t3(r, 0.0, *c3.values()), dtype=float)[np.ix_([0, 1], [0, 1, 3, 5])]
        assert np.allclose(faces, np.asarray(t2(r, 1, *c2), dtype=float), rtol=0, atol=1e-13)


def test_the_shared_gradient_and_divergence_are_the_cartesian_ones_in_cylindrical_components() -> None:
    # independent of every premise in the package: a polynomial vector field and a polynomial tensor
    # field in Cartesian coordinates, their gradient and divergence (first index) taken there and
    # rotated into (e_r, e_θ, e_z), against _increments' cylindrical formulas, at drawn points (all
    # nine gradient components and all three rows of the divergence, z included)
    import sympy as sp

    from morphosym.tube import _increments

    r, th, z = sp.Symbol("r", positive=True), *sp.symbols("theta z", real=True)
    x, y = r * sp.cos(th), r * sp.sin(th)
    X, Y, Z = sp.symbols("X Y Z", real=True)
    cart = {X: x, Y: y, Z: z}
    Q = sp.Matrix(
        [[sp.cos(th), sp.sin(th), 0], [-sp.sin(th), sp.cos(th), 0], [0, 0, 1]]
    )  # rows e_r, e_θ, e_z
    u = sp.Matrix([X**2 * Y + Z, X * Z - Y**3 + 2 * Z**2, X * Y * Z + X])
    H = u.jacobian([X, Y, Z])  # H_ij = ∂u_i/∂x_j
    S = sp.Matrix(3, 3, lambda p, i: (p + 1) * X**2 * Z + (i - 1) * Y * Z**2 + X * Y * (p - i) + i * Z)
    div = sp.Matrix([sum(sp.diff(S[p, i], (X, Y, Z)[p]) for p in range(3)) for i in range(3)])
    u_cyl = (Q * u.subs(cart)).applyfunc(sp.expand)
    grad = _increments.gradient(dict(zip("rtz", u_cyl, strict=True)), r, th, z)
    expected_grad = Q * H.subs(cart) * Q.T
    S_cyl = Q * S.subs(cart) * Q.T
    shared_div = _increments.divergence(
        {(a, b): S_cyl[m, k] for m, a in enumerate("rtz") for k, b in enumerate("rtz")}, r, th, z
    )
    expected_div = Q * div.subs(cart)
    rng = np.random.default_rng(7)
    for _ in range(3):
        at = {r: rng.uniform(0.5, 2.0), th: rng.uniform(0, 6.28), z: rng.uniform(-1, 1)}
        for m, a in enumerate("rtz"):
            for k, b in enumerate("rtz"):
                assert float(grad[(a, b)].subs(at)) == pytest.approx(
                    float(expected_grad[m, k].subs(at)), abs=1e-12
                )
            assert float(shared_div[a].subs(at)) == pytest.approx(float(expected_div[m].subs(at)), abs=1e-11)
