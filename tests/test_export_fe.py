"""The generated UMAT inside felupe and the dolfinx-0.5 drivers on the rod benchmarks of ``morphosym fe``,
against the registry's closed forms (1.19, 1.50a, 1.50c) at the benchmarks' tolerances."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from morphosym import chapter, constitutive, rod

pytest.importorskip("felupe")

from morphosym.export import proof, ufl, umat
from morphosym.export._felupe import umat_homeostasis, umat_load_control, umat_walls
from morphosym.export._harness import Umat, compile_umat
from morphosym.export._proof import dolfinx_available, run_dolfinx
from morphosym.fe import TOLERANCES

pytestmark = [
    pytest.mark.skipif(shutil.which("gfortran") is None, reason="needs gfortran (apt-get install gfortran)"),
    pytest.mark.xdist_group("export-fe"),
]
BULK = 1e6


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.getbasetemp().parent / "umat"


def _quadratic(norms, floor: float = 1e-15 * BULK) -> bool:
    """The last residuals of a Newton solve fall at least quadratically (r₂ ≤ 10 r₁²), or to the
    rounding floor of the bulk term (felupe's relative residual, about 1e-15 K/µ)."""
    tail = [r for r in norms if r > 0][-3:]
    return len(tail) >= 2 and tail[-1] <= max(10 * tail[-2] ** 2, floor) and tail[-2] > floor


def test_umat_in_felupe_between_walls_matches_1_19_quadratically(folder) -> None:
    library = compile_umat(umat(constitutive.neo_hookean(), "prescribed"), folder, "-O0")
    material = Umat(library, (1.0, BULK))
    run = umat_walls(material, 1.5, BULK, cells=(3, 2, 2))
    closed = float(chapter["1.19"].twin(t=0.5, mu=1.0))
    assert abs(run.value / closed - 1) < TOLERANCES["walls-neo-hookean"]
    assert all(_quadratic(n) for n in run.norms), run.norms
    # and the 1/K part is the model's, not the code's: first order in 1/K
    stiff = Umat(library, (1.0, 1e4))
    coarse = umat_walls(stiff, 1.5, 1e4, cells=(3, 2, 2)).value
    assert 50 < abs(coarse / closed - 1) / abs(run.value / closed - 1) < 200


def test_umat_with_a_users_energy_between_walls(folder) -> None:
    """A W parsed from text with named constants: the UMAT between walls against rod.walls_stress."""
    W = constitutive.parse_energy("a*(I1 - 3) + b*(I2 - 3)")
    values = (0.4, 0.1)
    material = Umat(compile_umat(umat(W, "prescribed"), folder, "-O0"), (*values, BULK))
    run = umat_walls(material, 1.5, BULK, cells=(3, 2, 2))
    closed = float(rod.walls_stress(0.5, constitutive.mooney_rivlin(*values)))
    assert abs(run.value / closed - 1) < TOLERANCES["walls-mooney-rivlin"]


def test_umat_in_felupe_reaches_the_homeostasis_of_1_50a(folder) -> None:
    library = compile_umat(umat(constitutive.neo_hookean(), "cauchy"), folder, "-O0")
    run = umat_homeostasis(Umat(library, (1.0, BULK, 1.0, -0.3, 1.0, 0.0, 0.0)), 1.0, 40, BULK)
    closed = float(chapter["1.50a"].twin(**{"lambda": 1.0}, sigma_star=-0.3, mu=1.0))
    assert abs(run.value / closed - 1) < TOLERANCES["homeostasis"]
    assert _quadratic(run.norms[0]) and run.iterations <= 5, run.norms[:3]


def test_umat_in_felupe_under_load_follows_1_50c_at_first_order(folder) -> None:
    library = compile_umat(umat(constitutive.neo_hookean(), "cauchy"), folder, "-O0")
    material = Umat(library, (1.0, BULK, 1.0, 0.2, 1.0, 0.0, 0.0))
    closed = float(chapter["1.50c"].twin(gamma_0=1.0, k=1.0, sigma=0.5, sigma_star=0.2, t=1.0))
    values = [umat_load_control(material, 0.5, 1.0, n, BULK).value for n in (16, 32)]
    errors = [abs(v / closed - 1) for v in values]
    assert 1.9 < errors[0] / errors[1] < 2.1  # backward Euler, first order, observed
    assert abs((2 * values[1] - values[0]) / closed - 1) < TOLERANCES["load-control"]


@pytest.mark.parametrize("opened", [False, True], ids=["intact", "opened"])
def test_umat_tube_is_felupes_own_grown_ring(folder, opened) -> None:
    """The UMAT's isochoric part (K = 0) in felupe's mixed form: the grown bilayer ring of ``fe.ring``
    (felupe's own neo-Hookean there) to rounding, stresses and opening alike (T.3, T.7)."""
    from morphosym.export._felupe import umat_ring
    from morphosym.fe import TUBE, ring

    library = compile_umat(umat(constitutive.neo_hookean(), "prescribed"), folder, "-O0")
    solution, norms = umat_ring(Umat(library, (1.0, 0.0)), **TUBE, bulk=BULK, radial=4, opened=opened)
    reference = ring(**TUBE, bulk=BULK, radial=4, opened=opened)
    assert abs(solution.kappa - reference.kappa) < 1e-10
    for name in ("hoop", "radial", "axial"):
        values, expected = getattr(solution, name), getattr(reference, name)
        assert np.abs(values - expected).max() < 1e-9 * np.abs(expected).max()
    assert all(_quadratic(n) for n in norms), norms


@pytest.mark.slow
def test_the_proof_table_passes_where_it_runs() -> None:
    rows = proof()
    assert not [r for r in rows if r.verdict == "FAIL"], [r.cells() for r in rows if r.verdict == "FAIL"]
    assert {r.benchmark for r in rows if r.target == "umat" and r.verdict == "pass"} == {
        "walls-neo-hookean",
        "walls-mooney-rivlin",
        "homeostasis",
        "load-control",
        "tube-residual",
        "tube-opening",
    }
    if dolfinx_available():
        assert all(r.verdict == "pass" for r in rows if r.target == "dolfinx-0.5")


# ----------------------------------------------------------------------------------------- dolfinx
_DOLFINX = pytest.mark.skipif(
    not dolfinx_available(), reason="needs Debian's python3-dolfinx under /usr/bin/python3"
)


@pytest.mark.dolfinx
@_DOLFINX
def test_dolfinx_05_walls_match_1_19(tmp_path) -> None:
    closed = float(chapter["1.19"].twin(t=0.5, mu=1.0))
    source = ufl(constitutive.neo_hookean(), "prescribed", api="dolfinx-0.5")
    errors = []
    for bulk in (1e4, BULK):
        value, iterations = run_dolfinx(source, "walls", {"g": 1.5, "constants": [1.0, bulk]}, tmp_path)
        errors.append(abs(value / closed - 1))
        assert iterations <= 10
    assert errors[1] < TOLERANCES["walls-neo-hookean"]
    assert 50 < errors[0] / errors[1] < 200  # first order in 1/K, as the felupe benchmark


@pytest.mark.dolfinx
@_DOLFINX
def test_dolfinx_05_growth_matches_1_50a_and_1_50c(tmp_path) -> None:
    source = ufl(constitutive.neo_hookean(), "cauchy", api="dolfinx-0.5")
    closed = float(chapter["1.50a"].twin(**{"lambda": 1.0}, sigma_star=-0.3, mu=1.0))
    arguments = {"constants": [1.0, BULK, 1.0, -0.3, 1.0, 0.0, 0.0], "dt": 1.0, "steps": 40}
    value, _ = run_dolfinx(source, "homeostasis", arguments, tmp_path)
    assert abs(value / closed - 1) < TOLERANCES["homeostasis"]
    closed = float(chapter["1.50c"].twin(gamma_0=1.0, k=1.0, sigma=0.5, sigma_star=0.2, t=1.0))
    values = []
    for steps in (16, 32):
        constants = [1.0, BULK, 1.0, 0.2, 1.0, 0.0, 0.0]
        arguments = {"load": 0.5, "constants": constants, "time": 1.0, "steps": steps}
        values.append(run_dolfinx(source, "load-control", arguments, tmp_path)[0])
    errors = [abs(v / closed - 1) for v in values]
    assert 1.9 < errors[0] / errors[1] < 2.1
    assert abs((2 * values[1] - values[0]) / closed - 1) < TOLERANCES["load-control"]
    # the same backward Euler as the UMAT's: the two codes agree to the solvers' tolerances
    library = compile_umat(umat(constitutive.neo_hookean(), "cauchy"))
    material = Umat(library, (1.0, BULK, 1.0, 0.2, 1.0, 0.0, 0.0))
    assert abs(umat_load_control(material, 0.5, 1.0, 32, BULK).value / values[1] - 1) < 1e-8


@pytest.mark.dolfinx
@_DOLFINX
@pytest.mark.parametrize("opened", [False, True], ids=["intact", "opened"])
def test_dolfinx_05_tube_matches_t3_and_t7(tmp_path, opened) -> None:
    """The module's ``ring`` driver ((u, p) form, p per cell) on the fe benchmark's tube at 16 and 32
    cells across the wall (and K = 1e5, 1e6 on 8): T.3's hoop stress and T.7's opening angle on their
    limit h → 0, K → ∞ within the benchmarks' tolerances, as ``morphosym fe`` judges them; the mesh
    error of second order and the limit well below the finest mesh's error."""
    from morphosym.export._proof import dolfinx_tube, ring_arguments

    source = ufl(constitutive.neo_hookean(), "prescribed", api="dolfinx-0.5")
    limit, iterations = dolfinx_tube(source, opened, tmp_path)
    assert abs(limit.limit) < TOLERANCES["tube-opening" if opened else "tube-residual"]
    assert abs(limit.limit) < abs(limit.signed[-1]) / 10
    assert 1.7 < limit.order < 2.3, limit.signed
    assert abs(limit.in_k) < 1e-5  # K = 1e6: the 1/K part is small
    if not opened:  # the intact ring's line Θ = π/2 stays straight and radial
        assert run_dolfinx(source, "ring", ring_arguments(4, False), tmp_path)[2] == pytest.approx(
            1.0, abs=1e-9
        )
    assert iterations <= 10
