"""The FE benchmarks on felupe (coarse meshes) and the reference export for other FE codes."""

from __future__ import annotations

import csv
import json
import sys

import numpy as np
import pytest
import sympy as sp

from morphosym import chapter, constitutive, rod, tube
from morphosym.cli import main
from morphosym.symbols import I1

felupe = pytest.importorskip("felupe")

from morphosym import fe  # noqa: E402  (after the skip: the module needs felupe)


def _relative(value: float, closed: float) -> float:
    return abs(value / closed - 1)


def test_walls_benchmark_matches_the_closed_form_and_converges_as_one_over_k() -> None:
    closed = rod.walls_stress(0.5, "neo-hookean", 1.0)
    errors = [_relative(fe.walls_stress(1.5, 1.0, bulk, cells=(3, 2, 2)), closed) for bulk in (1e3, 1e4)]
    assert errors[1] < 1e-5
    assert 8.0 < errors[0] / errors[1] < 12.0  # first order in 1/K, as the convergence study says


@pytest.mark.parametrize(
    "W",
    [constitutive.mooney_rivlin(0.4, 0.1), constitutive.gent(1.0, 20.0), constitutive.fung(1.0, 0.5)],
    ids=["mooney-rivlin", "gent", "fung"],
)
def test_any_energy_between_walls_matches_rod_walls_stress(W) -> None:
    closed = rod.walls_stress(0.5, W)
    errors = [_relative(fe.walls_energy(W, 1.5, bulk, cells=(3, 2, 2)), closed) for bulk in (1e3, 1e4)]
    assert errors[1] < 2e-5
    assert 8.0 < errors[0] / errors[1] < 12.0


def test_a_failed_newton_is_a_clear_error_not_a_traceback_from_felupe(monkeypatch) -> None:
    from felupe.tools._newton import NewtonConvergenceError

    def fail(self, **_):
        raise NewtonConvergenceError("Maximum number of iterations reached (not converged).")

    monkeypatch.setattr(felupe.Job, "evaluate", fail)  # every re-stepped try fails too
    with pytest.raises(fe.NotConverged, match=r"walls_stress\(g=1.5.*did not converge"):
        fe.walls_stress(1.5, 1.0, 1e4, cells=(2, 2, 2))


def test_a_wrong_energy_is_told_apart() -> None:
    # the FE of Mooney-Rivlin is not the neo-Hookean law of the same shear modulus: the check can fail
    W = constitutive.mooney_rivlin(0.4, 0.1)
    assert (
        _relative(fe.walls_energy(W, 1.5, 1e4, cells=(3, 2, 2)), rod.walls_stress(0.5, "neo-hookean", 1.0))
        > 0.05
    )


def test_small_strain_hooke_agrees_with_1_18_to_first_order_in_t() -> None:
    for t in (1e-2, 1e-3):
        difference = _relative(fe.walls_hooke(t, 3.0), chapter["1.18"].twin(t=t, E=3.0))
        assert 0.9 * t < difference < 1.1 * t  # the additive and the multiplicative law part at O(t²)


def test_free_uniform_growth_leaves_no_stress_in_felupe() -> None:
    G = np.diag([1.3, 1.1, 0.9])
    stress, F = fe.free_growth(G, 1.0, 1e4)
    assert stress < 1e-9 and np.allclose(F, G, atol=1e-12)  # stress-free, and grown by G
    assert fe.free_stress(1.3, 1.0, 1e4, cells=(2, 2, 2)) < 1e-9


def test_the_patch_test_tells_f_equals_ag_from_agt() -> None:
    G = np.array(fe.PATCH_GROWTH)
    stress, mismatch = fe.affine_growth(G, 1.0, 1e4)
    assert stress < 1e-9 and mismatch < 1e-12
    # the same boundary with the transposed growth in the material is stressed: the test has teeth
    material = fe.growth_material(1.0, 1e4, G.T)
    P = material.gradient([G.reshape(3, 3, 1, 1), np.zeros((0, 1, 1))])[0]
    assert np.max(np.abs(P)) > 1e-2  # against 1e-9 for the right order


def _energy(G: np.ndarray, F: np.ndarray) -> float:
    """ψ(F) = J_G W(F G⁻¹) with felupe's own energy function: the primitive statement of (1.35)."""
    elastic = felupe.NeoHooke(mu=1.0, bulk=100.0)
    A = np.einsum("iJ...,JK->iK...", F, np.linalg.inv(G))
    return float(np.linalg.det(G) * elastic.function([A, None])[0].item())


def test_the_growth_material_is_the_derivative_of_j_g_w_of_f_g_inverse() -> None:
    rng = np.random.default_rng(7)
    G = np.array(fe.PATCH_GROWTH)
    material = fe.growth_material(1.0, 100.0, G)
    F = G.reshape(3, 3, 1, 1) + 0.1 * rng.standard_normal((3, 3, 1, 1))
    state = np.zeros((0, 1, 1))
    P, tangent = material.gradient([F, state])[0], material.hessian([F, state])[0]
    h = 1e-6
    for i in range(3):
        for j in range(3):
            step = np.zeros((3, 3, 1, 1))
            step[i, j] = h
            dpsi = (_energy(G, F + step) - _energy(G, F - step)) / (2 * h)
            assert P[i, j, 0, 0] == pytest.approx(dpsi, abs=1e-7)
            dP = (material.gradient([F + step, state])[0] - material.gradient([F - step, state])[0]) / (2 * h)
            assert np.allclose(tangent[:, :, i, j, 0, 0], dP[..., 0, 0], atol=1e-6)


def test_homeostasis_at_the_quadrature_points_reaches_the_closed_form() -> None:
    for target in (-0.3, 2.0):
        closed = float(chapter["1.50a"].twin(**{"lambda": 1.0}, sigma_star=target, mu=1.0))
        assert fe.homeostasis(target, 1.0, 1e4) == pytest.approx(closed, rel=5e-5)
    assert fe.homeostasis(0.4, 1.0, 1e4) != pytest.approx(closed, rel=1e-2)  # another t*, another g∞


def test_load_control_grows_as_1_50c_and_heun_converges_at_second_order() -> None:
    closed = chapter["1.50c"].twin(gamma_0=1.0, k=1.0, sigma=0.5, sigma_star=0.2, t=1.0)
    errors = []
    for steps in (2, 4):
        ratio, stress = fe.load_control(0.5, 0.2, 1.0, 1e4, time=1.0, steps=steps)
        errors.append(abs(ratio / closed - 1))
        assert stress == pytest.approx(0.5, rel=1e-8)  # the follower load is the Cauchy stress
    assert errors[1] < 3e-4
    assert 3.0 < errors[0] / errors[1] < 5.0  # Heun's second order: the time step is the only error
    shrinking, _ = fe.load_control(-0.5, 0.2, 1.0, 1e4, time=1.0, steps=8)  # σ < t*: resorption
    resorbed = chapter["1.50c"].twin(gamma_0=1.0, k=1.0, sigma=-0.5, sigma_star=0.2, t=1.0)
    assert shrinking == pytest.approx(resorbed, rel=2e-3)
    assert shrinking < 1 < closed


def _tube(**changes):
    return tube.bilayer(**(fe.TUBE | changes))


def _richardson(coarse: float, fine: float) -> float:
    """The h → 0 limit from two meshes (h and h/2) of a second-order method."""
    return (4 * fine - coarse) / 3


def test_the_grown_ring_in_plane_strain_matches_the_bilayer_and_converges_in_h() -> None:
    closed = _tube()
    scale = np.max(np.abs(closed.stress(np.linspace(closed.a, closed.b, 101))[1]))
    errors, inner = [], []
    for radial in (4, 8):
        ring = fe.ring(**fe.TUBE, bulk=1e6, radial=radial)
        radial_stress, hoop, axial = closed.stress(ring.radius)
        errors.append(np.max(np.abs(ring.hoop - hoop)) / scale)
        assert np.max(np.abs(ring.radial - radial_stress)) / scale < 2 * errors[-1]
        assert np.max(np.abs(ring.axial - axial)) / scale < 2 * errors[-1]
        assert abs(ring.a / closed.a - 1) < 1e-3
        inner.append(ring.a)
    assert errors[1] < 5e-3
    assert 3.0 < errors[0] / errors[1] < 5.0  # second order in h
    assert abs(_richardson(*inner) / closed.a - 1) < 1e-5  # the h → 0 limit is the closed form's a
    swapped = _tube(mu_inner=fe.TUBE["mu_outer"], mu_outer=fe.TUBE["mu_inner"])
    assert abs(_richardson(*inner) / swapped.a - 1) > 1e-3  # the layers' moduli are told apart


def test_the_cut_ring_opens_by_the_closed_form_angle() -> None:
    angle = _tube().opening_angle()
    angles = []
    for radial in (4, 8):
        ring = fe.ring(**fe.TUBE, bulk=1e6, radial=radial, opened=True)
        angles.append(2 * np.pi * (1 - ring.kappa))
        assert ring.straightness < 1e-4  # far from the cut, a radial line stays straight
    errors = [abs(a / angle - 1) for a in angles]
    assert errors[1] < 0.01
    assert 3.0 < errors[0] / errors[1] < 5.0
    limit = _richardson(*angles)
    assert abs(limit / angle - 1) < 5e-4  # so a closed form 0.1 % off would fail
    for wrong in (_tube(mu_inner=2.0, mu_outer=1.0), _tube(inner=fe.TUBE["outer"], outer=fe.TUBE["inner"])):
        assert abs(limit / wrong.opening_angle() - 1) > 5e-3


def test_a_w_past_its_locking_stretch_is_refused() -> None:
    with pytest.raises(ValueError, match="leaves the domain of W"):
        fe.walls_energy(constitutive.gent(1.0, 0.3), 1.5, 1e4, cells=(2, 2, 2))


def test_moduli_in_pascals_give_the_same_relative_answer() -> None:
    # felupe's residual is relative: Newton's tolerance follows K/µ, not K (a tissue's µ of 1 MPa)
    closed = rod.walls_stress(0.5, "neo-hookean", 1e6)
    assert fe.walls_stress(1.5, 1e6, 1e10, cells=(3, 2, 2)) == pytest.approx(closed, rel=1e-5)
    W = constitutive.mooney_rivlin(4e5, 1e5)
    assert fe.walls_energy(W, 1.5, 1e10, cells=(3, 2, 2)) == pytest.approx(rod.walls_stress(0.5, W), rel=1e-5)
    assert fe.free_stress(1.3, 1e6, 1e10, cells=(2, 2, 2)) < 1e-9 * 1e6


def test_a_stress_near_the_bulk_modulus_is_refused() -> None:
    with pytest.raises(ValueError, match="not nearly incompressible"):
        fe.walls_stress(0.01, 1.0, 1e3, cells=(2, 2, 2))  # α = 100: σ = µ(α² − 1/α) ≈ 1e4 µ > K/100


def test_a_thin_outer_layer_keeps_its_cells() -> None:
    ring = fe.ring(0.5, 0.95, 1.0, (1.0, 1.1, 1.0), (1.0, 1.0, 1.0), radial=2, bulk=1e4)
    closed = tube.bilayer(0.5, 0.95, 1.0, (1.0, 1.1, 1.0), (1.0, 1.0, 1.0))
    assert abs(ring.a / closed.a - 1) < 1e-2 and ring.size == pytest.approx(0.45)  # the inner cell: 0.45


def _inner_row_radius(radial: int) -> float:
    """The mean current radius of the innermost cells, where tube-residual takes the closed form."""
    ring = fe.ring(**fe.TUBE, bulk=1e6, radial=radial)
    return float(np.mean(ring.radius[ring.row == 0]))


@pytest.mark.parametrize("name", ["tube-residual", "tube-opening"])
def test_the_tube_benchmarks_tell_a_closed_form_off_by_a_tenth_of_a_percent(name: str) -> None:
    """The review: T.3 and T.7 changed by 0.1 % still passed (errors 1.6e-3 <= 2e-3, 2.1e-3 <= 4e-3).
    The verdict is now on the h → 0, K → ∞ limit, with a tolerance ten times below 0.1 %."""
    b = fe.run_benchmark(name)
    assert b.passed and b.tolerance <= 1e-4
    for wrong in (1.001, 0.999):
        assert abs(b.fe / (b.closed * wrong) - 1) > b.tolerance
    assert b.mesh_order == pytest.approx(2.0, abs=0.2)  # the extrapolation's order, observed


def test_the_published_benchmarks_compare_with_the_registry_and_pass() -> None:
    # the table of `morphosym fe` and the document: its closed forms recomputed here, independently
    W = constitutive.mooney_rivlin(0.4, 0.1)
    expected = {
        "walls-hooke": chapter["1.18"].twin(t=1e-4, E=3.0),
        "walls-neo-hookean": rod.walls_stress(0.5, "neo-hookean", 1.0),
        "walls-mooney-rivlin": rod.walls_stress(0.5, W),
        "homeostasis": chapter["1.50a"].twin(**{"lambda": 1.0}, sigma_star=-0.3, mu=1.0),
        "load-control": chapter["1.50c"].twin(gamma_0=1.0, k=1.0, sigma=0.5, sigma_star=0.2, t=1.0),
        "tube-opening": _tube().opening_angle(),
        "tube-residual": _tube().stress(_inner_row_radius(fe.RADIAL[-1]))[1],
    }
    for name in fe.BENCHMARKS:
        b = fe.run_benchmark(name)
        assert b.passed, (name, b.error, b.tolerance)
        assert b.tolerance == fe.TOLERANCES[name] < 1e-2
        if name in expected:
            assert b.closed == pytest.approx(float(expected[name]), rel=1e-12), name
        assert abs(b.fe - b.closed) <= b.tolerance * max(1.0, abs(b.closed)) * 1.0000001


def test_observed_order_and_the_cache_round_trip() -> None:
    assert fe.observed_order([(1e3, 1e-4), (1e4, 1e-5), (1e5, 1e-6)], inverse=True) == pytest.approx(1.0)
    assert fe.observed_order([(0.1, 4e-2), (0.05, 1e-2)]) == pytest.approx(2.0)
    assert np.isnan(fe.observed_order([(1.0, 1e-17), (2.0, 1e-17)]))
    assert np.isnan(fe.observed_order([(1.0, 1e-3), (1.0, 2e-3)]))  # one parameter: no slope
    with pytest.raises(ValueError, match="finite"):
        fe.observed_order([(1.0, float("nan")), (2.0, 1e-3)])
    b = fe.Benchmark(
        "x", "1.19", "q", 1.0, 1.0, 0.0, ((1e3, 1e-4),), 1.0, ((0.5, 1e-3),), 2.0, tolerance=1e-3
    )
    assert fe.Benchmark.from_dict(b.as_dict()) == b and b.passed
    assert not fe.Benchmark("x", "1.19", "q", 1.0, 1.0, 1e-2, (), 1.0, tolerance=1e-3).passed
    assert b.order_text() == "1.00 in 1/K; 2.00 in h"


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"mu": 0.0}, "mu must be a positive"),
        ({"bulk": 10.0}, "bulk must be at least 100 mu"),
        ({"growth": np.diag([1.0, 0.0, 1.0])}, "growth must have positive entries"),
        ({"growth": np.eye(2)}, "growth must be a finite 3×3"),
        ({"growth": np.diag([1.0, -1.0, -1.0]) @ np.array([[0, 1, 0], [1, 0, 0], [0, 0, 1]])}, "det G > 0"),
    ],
)
def test_bad_fe_input_names_its_parameter(kwargs, message) -> None:
    arguments = {"mu": 1.0, "bulk": 1e4, "growth": np.eye(3)} | kwargs
    with pytest.raises(ValueError, match=message):
        fe.growth_material(**arguments)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: fe.walls_stress(1.2, 1.0, 1e4, cells=(1, 2, 2)), "cells must be"),
        (lambda: fe.walls_stress(1.2, 1.0, 1e4, cells=(3, 2)), "cells must be"),
        (lambda: fe.energy_material(constitutive.mooney_rivlin(), 1e4), "numeric constants"),
        (lambda: fe.energy_material(constitutive.mooney_rivlin(0.4, 0.1), 50.0), "bulk must be at least 100"),
        (lambda: fe.energy_material(sp.atan(I1 - 3) + I1, 1e4), "may use only"),
        (lambda: fe.small_strain_material(1.0, 0.5, np.eye(3)), "nu must be"),
        (lambda: fe.small_strain_material(-1.0, 0.3, np.eye(3)), "E must be"),
        (lambda: fe.growth_mixed(np.array([[1.0, -1.0]]), 1e4, np.eye(3)), "mu must be positive numbers"),
        (lambda: fe.load_control(0.5, 0.2, 1.0, 1e4, steps=0), "steps must be"),
        (lambda: fe.load_control(0.5, 0.2, 1.0, 1e4, time=float("nan")), "time must be"),
        (lambda: fe.ring(0.5, 0.4, 1.0, (1, 1, 1), (1, 1, 1)), "0 < A < H < B"),
        (lambda: fe.ring(0.5, 0.75, 1.0, (1, 0, 1), (1, 1, 1)), "inner must be three positive"),
        (lambda: fe.ring(0.5, 0.75, 1.0, (1, 1, 1), (1, 1, 1), radial=1), "radial must be"),
        (lambda: fe.ring(0.5, 0.75, 1.0, (1, 1, 1), (1, 1, 1), mu_outer=0), "mu_outer must be"),
        (lambda: fe.ring(0.5, 0.75, 1.0, (1, 1, 1), (1, 1, 1), bulk=10), "bulk must be at least"),
        (lambda: fe.walls_stress(1.5, 1.0, 1e12), r"at most 1e\+08 mu"),
        (lambda: fe.walls_stress("1.5x", 1.0, 1e4), "g must be a positive"),
        (lambda: fe.homeostasis(-0.3, 1.0, 1e4, k=0.0), "k must be a positive"),
        (lambda: fe.homeostasis(-0.3, 1.0, 1e4, k=-1.0), "k must be a positive"),
        (lambda: fe.homeostasis("x", 1.0, 1e4), "target must be a finite real"),
        (lambda: fe.load_control(0.5, 0.2, 1.0, 1e4, steps=True), "steps must be an integer"),
        (lambda: fe.load_control(0.5, 0.2, 1.0, 1e4, time="one"), "time must be a positive"),
        (lambda: fe.load_control(None, 0.2, 1.0, 1e4), "load must be a finite real"),
        (lambda: fe.growth_material(1.0, 1e4, np.eye(3) * (1 + 1j)), "real tensor"),
        (lambda: fe.growth_mixed(np.ones((2, 2)), 1e4, np.eye(3)), "shape 1×cells"),
        (lambda: fe.growth_mixed("a", 1e4, np.eye(3)), "mu must be positive numbers"),
        (lambda: fe.energy_material(sp.cosh(I1 - 3), 1e4), "may use only"),
        # the review: a TypeError from SymPy's float() where the README promises a ValueError naming W
        (lambda: fe.energy_material(sp.log(I1 - 3), 1e4), "W must have a finite real shear modulus"),
        (lambda: fe.walls_hooke(-1.5, 1.0), "t must be > -1"),
        (lambda: fe.free_growth(np.array(fe.PATCH_GROWTH), 1.0, 1e4), "diagonal"),
        (lambda: fe.affine_growth(np.eye(3), 1.0, 1e4, cells=(2, 2, 2)), "interior nodes"),
        (lambda: fe.growth_material(1.0, 1e4, 1e150 * np.eye(3)), "entries below 1e6"),
        (lambda: fe.growth_material(1.0, 1e4, [[1, 0], [0, 1, 0], [0, 0, 1]]), "growth must be a finite"),
        (lambda: fe.growth_material(1.0, 1e4, np.diag([1.0, np.nan, 1.0])), "non-finite entry"),
        (lambda: fe.grow("neo", np.eye(3)), "elastic must be a felupe material"),
        (lambda: fe.ring(0.5, 0.75, 1.0, (1, 1, 1), (1, 1, 1), opened="no"), "opened must be True or False"),
        (lambda: fe.run_benchmark(["walls-hooke"]), "unknown FE benchmark"),
        (lambda: fe.walls_stress(1.5, 1.0, 1e4, cells=(3.0, 2, 2)), "cells must be three integers"),
    ],
)
def test_bad_input_to_the_benchmarks_is_a_value_error_naming_it(call, message) -> None:
    with pytest.raises(ValueError, match=message):
        call()


def test_the_fe_command_prints_the_table(capsys) -> None:
    assert main(["fe", "walls-neo-hookean"]) == 0
    out = capsys.readouterr().out
    assert "walls-neo-hookean" in out and "(1.19)" in out and "in 1/K" in out and "mesh-exact" in out
    assert "passed (<= 1e-06)" in out
    assert main(["fe", "no-such-benchmark"]) == 2


def test_without_felupe_the_fe_command_says_which_extra(monkeypatch, capsys) -> None:
    monkeypatch.setitem(sys.modules, "felupe", None)  # import felupe now fails
    assert main(["fe"]) == 2
    assert 'pip install -e ".[fe]"' in capsys.readouterr().err


def test_reference_csv_reads_back_as_the_twin(tmp_path) -> None:
    out = tmp_path / "ref.csv"
    assert main(["reference", "1.19", "--grid", "t=0:2:21", "--format", "csv", "--out", str(out)]) == 0
    lines = out.read_text().splitlines()
    header = {
        line.split(":", 1)[0][2:]: json.loads(line.split(":", 1)[1])
        for line in lines
        if line.startswith("# ")
    }
    assert header["label"] == "1.19" and header["checks"][0]["passed"] and header["morphosym"]
    rows = list(csv.DictReader(line for line in lines if not line.startswith("#")))
    assert len(rows) == 21
    t = np.array([float(r["t"]) for r in rows])
    values = np.array([float(r["value"]) for r in rows])
    assert np.array_equal(values, chapter["1.19"].twin(t=t, mu=1.0))


def test_reference_json_and_list(tmp_path, capsys) -> None:
    out = tmp_path / "ref.json"
    assert (
        main(["reference", "1.21a", "--grid", "sigma_star=-2:2:5", "--grid", "mu=2", "--out", str(out)]) == 0
    )
    data = json.loads(out.read_text())
    assert [row["mu"] for row in data["values"]] == [2.0] * 5 and data["equation"]
    assert main(["reference", "--list"]) == 0
    listed = capsys.readouterr().out
    assert "1.19" in listed and "FE benchmarks" in listed
    assert main(["reference", "1.19", "--grid", "t=0:2"]) == 2
