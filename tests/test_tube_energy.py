"""The tube for any energy W(I1, I2) (the ``W=`` keyword of ``tube.bilayer`` and ``tube.folding``):
the quadrature path against the neo-Hookean closed forms, against an energy minimisation, against
the moduli's definition, and Mooney–Rivlin's plane-strain equivalence to neo-Hookean."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import sympy as sp

from morphosym import constitutive
from morphosym.symbols import I1, I2
from morphosym.tube import _energy, _general, bilayer, folding

RADII = (1.0, 1.25, 2.0)
INNER, OUTER = (1.3, 1.2, 1.0), (1.0, 1.05, 1.0)
GENT = constitutive.gent(1.0, 0.5)  # a short chain (Jm = 0.5): far from neo-Hookean at these stretches


def _density(W: sp.Expr):
    return sp.lambdify((I1, I2), W, "numpy")  # takes complex numbers: the minimiser's complex steps


def test_neo_hookean_through_the_quadrature_path_is_the_closed_form() -> None:
    for axial in ("plane-strain", "free"):
        closed = bilayer(*RADII, INNER, OUTER, 1.0, 3.0, axial=axial)
        quad = bilayer(*RADII, INNER, OUTER, 1.0, 3.0, axial=axial, W=constitutive.neo_hookean(1))
        assert isinstance(quad, _general.GeneralBilayer)
        assert quad.a == pytest.approx(closed.a, rel=1e-13)
        assert quad.axial_stretch == pytest.approx(closed.axial_stretch, rel=1e-13)
        r = np.linspace(closed.a, closed.b, 9)
        np.testing.assert_allclose(np.array(quad.stress(r)), np.array(closed.stress(r)), atol=1e-12)
        assert quad.hoop_jump == pytest.approx(closed.hoop_jump, abs=1e-12)
        assert abs(quad.axial_force()) < 1e-12 if axial == "free" else True
    plane = bilayer(*RADII, INNER, OUTER, 1.0, 3.0, W=constitutive.neo_hookean(1))
    assert plane.opening_angle() == pytest.approx(
        bilayer(*RADII, INNER, OUTER, 1.0, 3.0).opening_angle(), abs=1e-11
    )


def test_a_gent_tube_is_the_minimum_of_its_energy() -> None:
    # the energy minimiser knows only W (no stress, no moduli): a, λ and κ at its stationary points
    growth, moduli = (INNER, OUTER), (1.0, 3.0)
    densities = (_density(GENT), _density(GENT))
    plane = bilayer(*RADII, INNER, OUTER, *moduli, W=GENT)
    assert plane.a == pytest.approx(
        _energy.inner_radius(RADII, growth, moduli, densities=densities), rel=1e-10
    )
    free = bilayer(*RADII, INNER, OUTER, *moduli, axial="free", W=GENT)
    a, lam = _energy.free_tube(RADII, growth, moduli, densities)
    assert (free.a, free.axial_stretch) == pytest.approx((a, lam), rel=1e-9)
    assert abs(free.axial_force()) < 1e-10
    a, kappa = _energy.opened_ring(RADII, growth, moduli, densities)
    opened = plane.opened()
    assert (opened.a, opened.kappa) == pytest.approx((a, kappa), rel=1e-9)
    # the energy matters: the Gent tube is not the neo-Hookean one
    neo = bilayer(*RADII, INNER, OUTER, *moduli)
    assert abs(plane.opening_angle() - neo.opening_angle()) > 1e-3
    assert abs(plane.stress(plane.a)[1] - neo.stress(neo.a)[1]) > 1e-2


@pytest.mark.parametrize("W", [GENT, constitutive.fung(1.0, 0.7), constitutive.mooney_rivlin(0.3, 0.2)])
def test_the_moduli_are_the_second_derivatives_of_the_energy_in_F(W) -> None:
    # A_piqj = F_pα F_qβ ∂²W/∂F_iα ∂F_jβ at F = diag(α_r, α_θ, α_z), W a function of the whole F
    F = sp.Matrix(3, 3, sp.symbols("F0:9", real=True))
    C = F.T * F
    i1 = C.trace()
    i2 = (i1**2 - (C * C).trace()) / 2
    w = W.subs({I1: i1, I2: i2}, simultaneous=True)
    at, az = 1.35, 0.9
    stretches = (1 / (at * az), at, az)
    point = {F[i, j]: (stretches[i] if i == j else 0.0) for i in range(3) for j in range(3)}
    made = _general.material(W)

    def modulus(p: int, i: int, q: int, j: int) -> float:
        second = sp.diff(w, F[i, p], F[j, q]).subs(point)
        return float(stretches[p] * stretches[q] * second)

    # the plane system's A_piqj multiplies ∂u_j/∂x_q in ṡ_pi: A_rθrθ (p = r, i = θ, q = r, j = θ)
    # multiplies ∂u_θ/∂r in ṡ_rθ
    r, t = 0, 1
    expected = [
        modulus(r, r, r, r),
        modulus(t, t, t, t),
        modulus(r, r, t, t),
        modulus(r, t, r, t),
        modulus(t, r, t, r),
        modulus(r, t, t, r),
    ]
    got = [float(m) for m in made.moduli(at, az)]
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("face", ["free", "fixed"])
def test_mooney_rivlin_folds_as_neo_hookean_in_plane_strain(face) -> None:
    # in plane strain (α_z = 1, α_r α_θ = 1) I2 = I1: C1(I1 − 3) + C2(I2 − 3) is neo-Hookean with
    # µ = 2(C1 + C2), so its bifurcation is too, though its moduli (A_rrθθ, A_rθθr ≠ 0) and p̄ differ
    c1, c2 = 0.35, 0.15
    neo = folding(1.0, 1.15, 2.0, mu_inner=1.0, mu_outer=3.0, outer_face=face)
    mr = folding(
        1.0, 1.15, 2.0, mu_inner=1.0, mu_outer=3.0, outer_face=face, W=constitutive.mooney_rivlin(c1, c2)
    )
    assert math.isfinite(neo.critical(6))
    assert mr.critical(6) == pytest.approx(neo.critical(6), abs=1e-10)
    # a changed inner modulus is seen (scaling both layers' energies alike would leave g_cr alone)
    skewed = (constitutive.mooney_rivlin(0.4, 0.15), constitutive.neo_hookean(1))
    changed = folding(1.0, 1.15, 2.0, mu_inner=1.0, mu_outer=3.0, outer_face=face, W=skewed)
    assert abs(changed.critical(6) - neo.critical(6)) > 1e-3


def test_gent_folding_by_both_solvers() -> None:
    args = {"mu_inner": 1.0, "mu_outer": 2.0, "outer_face": "fixed", "W": constitutive.gent(1.0, 2.0)}
    by_collocation = folding(1.0, 1.2, 2.0, **args).critical(6)
    by_compound = folding(1.0, 1.2, 2.0, **args, method="compound").critical(6)
    assert by_collocation == pytest.approx(by_compound, abs=1e-9)
    neo = folding(1.0, 1.2, 2.0, mu_inner=1.0, mu_outer=2.0, outer_face="fixed").critical(6)
    assert abs(by_collocation - neo) > 1e-3  # the stiffening chain changes the onset


@pytest.mark.parametrize(
    ("W", "named"),
    [
        (constitutive.gent(), "W"),  # symbolic constants: no numbers to solve with
        ("I1 - 3", "W"),
        ((constitutive.gent(1.0, 3.0),), "W"),
        ((constitutive.neo_hookean(1), constitutive.fung()), "W_outer"),
        (-constitutive.neo_hookean(1), "W"),  # a negative shear modulus
        (sp.sqrt(I1 - 3), "W"),  # no finite shear modulus at rest
        (sp.Function("f")(I1), "W"),
        (sp.floor(I1) + (I1 - 3) / 2, "W"),
        ((sp.Symbol("I1") - 3) / 2, "morphosym.symbols.I1"),  # a symbol that is not the invariant
        ((1 + sp.I) * (I1 - 3) / 2, "W"),
    ],
)
def test_a_bad_energy_is_named(W, named) -> None:
    with pytest.raises(ValueError, match=named):
        folding(1.0, 1.2, 2.0, W=W)
    with pytest.raises(ValueError, match=named):
        bilayer(*RADII, INNER, OUTER, W=W)


def test_a_state_beyond_the_energy_s_domain_is_refused() -> None:
    # Gent's W₁ = µ/2 / (1 − (I1 − 3)/J_m) stays finite past its pole, with its sign flipped: W itself
    # (a logarithm there of a negative number) is what tells the state is outside: a root of σ_rr(b)
    # past the pole was once returned; the root inside the domain is the energy's minimum
    gent = constitutive.gent(1.0, 1.0)
    inside = bilayer(1.0, 1.25, 2.0, (2.0, 2.0, 1.0), OUTER, 1.0, 3.0, W=gent)
    densities = (_density(gent), _density(gent))
    minimum = _energy.inner_radius(RADII, ((2.0, 2.0, 1.0), OUTER), (1.0, 3.0), densities=densities)
    assert inside.a == pytest.approx(minimum, rel=1e-10)
    with pytest.raises(ValueError, match="energy's domain"):
        bilayer(1.0, 1.25, 2.0, (2.0, 2.0, 1.0), OUTER, 1.0, 3.0, W=constitutive.gent(1.0, 0.1))
    # the folding scan ends where the base state does: no root is taken from the pole
    tight = folding(1.0, 1.2, 2.0, mu_outer=2.0, outer_face="fixed", W=constitutive.gent(1.0, 0.5))
    assert tight.critical(6) == math.inf
    with pytest.raises(ValueError, match="resolve in float64"):  # moduli beyond float64's range
        folding(1.0, 1.2, 2.0, mu_outer=2.0, outer_face="fixed", W=constitutive.fung(1.0, 1e3)).critical(6)


@pytest.mark.parametrize(
    ("radii", "inner"),
    [((1.0, 1.25, 2.0), (1000.0, 1.0, 1.0)), ((1e-3, 1.0, 1e3), INNER), ((1e-6, 1.0, 1.0 + 1e-6), INNER)],
)
def test_the_quadrature_holds_over_decades_of_radius(radii, inner) -> None:
    closed = bilayer(*radii, inner, OUTER, 1.0, 3.0)
    quad = bilayer(*radii, inner, OUTER, 1.0, 3.0, W=constitutive.neo_hookean(1))
    assert quad.a == pytest.approx(closed.a, rel=1e-9)
    r = np.geomspace(closed.a, closed.b, 7)
    scale = np.max(np.abs(np.array(closed.stress(r))))
    np.testing.assert_allclose(np.array(quad.stress(r)), np.array(closed.stress(r)), atol=1e-9 * scale)


def test_the_general_tube_opens_as_the_closed_form_does_and_keeps_its_inputs() -> None:
    import pickle

    # cut open in plane strain with no pressure, whatever the tube's own axial condition (T.6, T.7)
    free = bilayer(*RADII, INNER, OUTER, 1.0, 3.0, axial="free", W=constitutive.neo_hookean(1))
    closed = bilayer(*RADII, INNER, OUTER, 1.0, 3.0, axial="free")
    assert free.opening_angle() == pytest.approx(closed.opening_angle(), abs=1e-11)
    assert (free.A, free.inner, free.mu_outer, free.axial) == (1.0, INNER, 3.0, "free")
    assert pickle.loads(pickle.dumps(free)) == free and hash(free) == hash(pickle.loads(pickle.dumps(free)))


# ------------------------------------------------------------------ W= in buckling (T.8, T.9)
@pytest.mark.parametrize("W", [GENT, constitutive.fung(1.0, 0.7), constitutive.mooney_rivlin(0.3, 0.2)])
@pytest.mark.parametrize("stretches", [(1.35, 0.9), (0.8**-0.5, 0.8)])  # unequal; and α_r = α_θ
def test_the_3d_moduli_are_the_second_derivatives_of_the_energy_in_F(W, stretches) -> None:
    # all fifteen principal moduli of the Euler mode's equations, A_piqj = F_pα F_qβ ∂²W/∂F_iα ∂F_jβ
    from morphosym.tube import incremental

    F = sp.Matrix(3, 3, sp.symbols("F0:9", real=True))
    C = F.T * F
    i1 = C.trace()
    i2 = (i1**2 - (C * C).trace()) / 2
    w = W.subs({I1: i1, I2: i2}, simultaneous=True)
    at, az = stretches
    alpha = (1 / (at * az), at, az)
    point = {F[i, j]: (alpha[i] if i == j else 0.0) for i in range(3) for j in range(3)}
    index = {"r": 0, "t": 1, "z": 2}

    def modulus(name: str) -> float:
        p, i, q, j = (index[c] for c in name[2:])  # A_piqj multiplies ∂u_j/∂x_q in ṡ_pi
        return float(alpha[p] * alpha[q] * sp.diff(w, F[i, p], F[j, q]).subs(point))

    moduli, _ = _general.moduli_3d(_general.material(W).energy)
    got = [float(m) for m in moduli(at, az)]
    np.testing.assert_allclose(got, [modulus(n) for n in incremental.MODULI], rtol=1e-12, atol=1e-12)


def test_the_incremental_stress_holds_every_nonzero_modulus_of_the_energy() -> None:
    # the incremental equations assemble ṡ_pi from A_piqj by name (_increments.modulus_name): every one
    # of the 81 components of F_pα F_qβ ∂²W/∂F_iα ∂F_jβ at a diagonal F is either zero or the named
    # modulus, for an energy with all of them nonzero (Mooney–Rivlin, unequal stretches)
    from morphosym.tube import _increments, incremental

    W = constitutive.mooney_rivlin(0.3, 0.2)
    F = sp.Matrix(3, 3, sp.symbols("F0:9", real=True))
    C = F.T * F
    i1 = C.trace()
    w = W.subs({I1: i1, I2: (i1**2 - (C * C).trace()) / 2}, simultaneous=True)
    at, az = 1.35, 0.9
    alpha = (1 / (at * az), at, az)
    point = {F[i, j]: (alpha[i] if i == j else 0.0) for i in range(3) for j in range(3)}
    moduli, _ = _general.moduli_3d(_general.material(W).energy)
    named = dict(zip(incremental.MODULI, (float(m) for m in moduli(at, az)), strict=True))
    axes = "rtz"
    tensor = np.zeros((3, 3, 3, 3))
    for p, i, q, j in np.ndindex(3, 3, 3, 3):
        value = float(alpha[p] * alpha[q] * sp.diff(w, F[i, p], F[j, q]).subs(point))
        name = _increments.modulus_name(axes[p], axes[i], axes[q], axes[j])
        if name is None:
            assert abs(value) < 1e-12, (axes[p], axes[i], axes[q], axes[j], value)
        else:
            assert value == pytest.approx(named[name], rel=1e-12), name
        tensor[p, i, q, j] = value
    # and the stress law built from the names is the full contraction ṡ_pi = A_piqj ∂u_j/∂x_q + p̄ ∂u_p/∂x_i
    # − ṗ δ_pi of that tensor, at a drawn gradient (every modulus distinct here: a swapped or dropped
    # name in any of the nine components fails)
    rng = np.random.default_rng(20261222)
    gradient = rng.uniform(-1.0, 1.0, (3, 3))  # [j, q] = ∂u_j/∂x_q
    pbar, pdot = 0.7, -0.4
    grad = {(axes[j], axes[q]): float(gradient[j, q]) for j in range(3) for q in range(3)}
    built = _increments.nominal_stress(grad, named, pbar, pdot)
    full = np.einsum("piqj,jq->pi", tensor, gradient) + pbar * gradient - pdot * np.eye(3)
    for p, i in np.ndindex(3, 3):
        assert float(built[(axes[p], axes[i])]) == pytest.approx(full[p, i], rel=1e-12, abs=1e-12), (p, i)


def test_neo_hookean_buckling_through_the_general_moduli_is_the_closed_path() -> None:
    from morphosym.tube import euler_buckling
    from morphosym.tube.buckling import grown_buckling

    neo = constitutive.neo_hookean(1)
    assert euler_buckling(0.5, 1.0, 20.0, W=neo) == pytest.approx(euler_buckling(0.5, 1.0, 20.0), abs=1e-13)
    layers, radii = ((1.0, 1.1, 1.0), (1.0, 1.0, 1.0)), (0.5, 0.75, 1.0)
    closed = grown_buckling(*radii, *layers, 20.0, 0.5, 1.0)
    general = grown_buckling(*radii, *layers, 20.0, 0.5, 1.0, W=neo)
    assert general.stretch == pytest.approx(closed.stretch, abs=1e-13)
    assert general.free_stretch == pytest.approx(closed.free_stretch, abs=1e-13)
    assert general.force == pytest.approx(closed.force, rel=1e-9)


@pytest.mark.parametrize("W", [constitutive.gent(1.0, 2.0), constitutive.mooney_rivlin(0.3, 0.2)])
def test_a_tube_of_any_energy_buckles_at_euler_s_strain_in_the_slender_limit(W) -> None:
    # any incompressible W is Hookean with E = 3µ at small strain: 1 − ε_cr/ε_E falls as (B/L)²
    from morphosym.tube.buckling import collocation_buckling, critical_strain, euler_strain

    gaps = []
    for L in (20.0, 40.0, 80.0):
        strain = critical_strain(0.5, 1.0, L, W=W)
        gaps.append(1.0 - strain / euler_strain(0.5, 1.0, L))
        assert 1.0 - strain == pytest.approx(collocation_buckling(0.5, 1.0, L, W=W), abs=1e-11)
    assert gaps[0] > 0
    for coarse, fine in itertools.pairwise(gaps):
        assert coarse / fine == pytest.approx(4.0, rel=0.05)
    # the energy matters away from the limit: a short chain stiffens the tube
    short = critical_strain(0.5, 1.0, 10.0, W=constitutive.gent(1.0, 0.3))
    assert abs(short - critical_strain(0.5, 1.0, 10.0)) > 1e-4


def test_a_grown_gent_tube_by_both_solvers_and_a_bad_energy_named() -> None:
    from morphosym.tube.buckling import grown_buckling

    radii, layers = (0.5, 0.75, 1.0), ((1.0, 1.1, 1.0), (1.0, 1.0, 1.0))
    pair = (GENT, constitutive.neo_hookean(1))
    shooting = grown_buckling(*radii, *layers, 20.0, 0.5, 1.0, W=pair)
    collocation = grown_buckling(*radii, *layers, 20.0, 0.5, 1.0, W=pair, method="collocation")
    assert collocation.stretch == pytest.approx(shooting.stretch, abs=1e-11)
    assert shooting.force < 0
    neo = grown_buckling(*radii, *layers, 20.0, 0.5, 1.0)
    assert abs(shooting.stretch - neo.stretch) > 1e-6  # the Gent mucosa is seen
    with pytest.raises(ValueError, match="W"):
        grown_buckling(*radii, *layers, 20.0, W=sp.Symbol("c") * (I1 - 3))
    from morphosym.tube import euler_buckling

    with pytest.raises(ValueError, match="W"):
        euler_buckling(0.5, 1.0, 20.0, W=sp.Symbol("c") * (I1 - 3))
