"""The generated UMAT, compiled by gfortran and called through ctypes, against independent references.

The references are never the generated code: the Cauchy stress from complex-step derivatives of
Ψ(A) in numpy and from morphosym's symbolic ``cauchy_stress``; the tangent from central differences
of the Kirchhoff stress under Jaumann perturbations F̂ = F + ε/2 (eₖ⊗eₗ + eₗ⊗eₖ) F; the growth
update from the registry's closed forms (1.50a), (1.50c). Mutants with a dropped term must fail.
"""

from __future__ import annotations

import itertools
import shutil

import numpy as np
import pytest
import sympy as sp

from morphosym import chapter, constitutive
from morphosym.export import props, umat
from morphosym.export._harness import Umat, compile_umat, uniaxial_point
from morphosym.symbols import I1, I2

pytestmark = [
    pytest.mark.skipif(shutil.which("gfortran") is None, reason="needs gfortran (apt-get install gfortran)"),
    # one worker generates and compiles every UMAT once (SymPy's derivatives are the slow part)
    pytest.mark.xdist_group("export"),
]

_VI, _VJ = (0, 1, 2, 0, 0, 1), (0, 1, 2, 1, 2, 2)
_USER = "c1*(I1 - 3) + c2*(I2 - 3)**2 + c3*(I1 - 3)**3"  # the user's own W, named constants

#: energy name -> (W with symbolic constants, their values in PROPS order)
ENERGIES = {
    "neo-hookean": (constitutive.neo_hookean(), (1.3,)),
    "mooney-rivlin": (constitutive.mooney_rivlin(), (0.4, 0.15)),
    "gent": (constitutive.gent(), (1.0, 20.0)),
    "fung": (constitutive.fung(), (1.0, 0.6)),
    "user": (constitutive.parse_energy(_USER), (0.5, 0.2, 0.1)),
}


@pytest.fixture(scope="session")
def libraries(tmp_path_factory):
    """Each generated UMAT compiled once per session (cached by its source's hash)."""
    folder = tmp_path_factory.getbasetemp().parent / "umat"
    built: dict[tuple[str, str, str | None], object] = {}

    def get(energy: str, law: str, mutant: str | None = None):
        key = (energy, law, mutant)
        if key not in built:
            built[key] = compile_umat(umat(ENERGIES[energy][0], law, _mutant=mutant), folder, "-O0")
        return built[key]

    return get


def _props(energy: str, law: str, bulk_ratio: float = 100.0, directions=None) -> tuple[float, ...]:
    values = ENERGIES[energy][1]
    W = ENERGIES[energy][0]
    mu = float(constitutive_shear(W, values))
    out = (*values, bulk_ratio * mu)
    if law != "prescribed":
        # k < 0 for the Eshelby law: the sign that matches (1.50), stable (1.51d)
        out = (*out, 0.7, 0.3 * mu) if law == "cauchy" else (*out, -0.7, -0.2 * mu)
        if directions is not None:
            out = (*out, *directions)
    return out


def constitutive_shear(W: sp.Expr, values) -> float:
    """The small-strain shear modulus 2 (W₁ + W₂) at I1 = I2 = 3 of W with its constants."""
    from morphosym.export._kinematics import constants

    numeric = W.subs(dict(zip(constants(W), values, strict=True)))
    return float(2 * (sp.diff(numeric, I1) + sp.diff(numeric, I2)).subs({I1: 3, I2: 3}))


def _numeric_energy(energy: str, bulk: float):
    """Ψ(A) in numpy (complex-safe): W lambdified at the isochoric invariants plus K/2 (J − 1)²."""
    from morphosym.export._kinematics import constants

    W, values = ENERGIES[energy]
    numeric = W.subs(dict(zip(constants(W), values, strict=True)))
    w = sp.lambdify((I1, I2), numeric, "numpy")

    def psi(A: np.ndarray):
        C = A.T @ A
        J = np.linalg.det(A)
        first = np.trace(C)
        second = (first**2 - np.trace(C @ C)) / 2
        return w(J ** (-2 / 3) * first, J ** (-4 / 3) * second) + bulk / 2 * (J - 1) ** 2

    return psi


def _complex_step_cauchy(psi, A: np.ndarray) -> np.ndarray:
    """T = (1/J) ∂Ψ/∂A Aᵀ with ∂Ψ/∂A by complex steps (exact to rounding)."""
    h = 1e-30
    P = np.zeros((3, 3))
    for i in range(3):
        for j in range(3):
            shifted = A.astype(complex)
            shifted[i, j] += 1j * h
            P[i, j] = psi(shifted).imag / h
    return P @ A.T / np.linalg.det(A)


def _draw(rng: np.random.Generator, size: float = 0.15) -> tuple[np.ndarray, np.ndarray]:
    """A deformation F and a growth G near the identity (det near 1: a nearly incompressible body)."""
    F = np.eye(3) + size * rng.standard_normal((3, 3))
    G = np.eye(3) + size * rng.standard_normal((3, 3))
    G /= np.cbrt(np.linalg.det(G)) / (1 + 0.1 * rng.uniform(-1, 1))
    F *= np.cbrt(np.linalg.det(G) / np.linalg.det(F)) * (1 + 0.002 * rng.uniform(-1, 1))
    return F, G


def _jaumann_difference(material: Umat, F: np.ndarray, G: np.ndarray, dtime: float, eps: float) -> np.ndarray:
    """(τ(F̂₊) − τ(F̂₋))/(2ε J) under F̂ = F ± ε/2 (eₖ⊗eₗ + eₗ⊗eₖ) F, in Voigt order (the DDSDDE)."""
    J = np.linalg.det(F)
    out = np.zeros((6, 6))
    for b in range(6):
        E = np.zeros((3, 3))
        E[_VI[b], _VJ[b]] += 0.5
        E[_VJ[b], _VI[b]] += 0.5
        taus = []
        for sign in (1, -1):
            Fh = F + sign * eps * E @ F
            taus.append(np.linalg.det(Fh) * material(Fh, G, dtime)[0])
        d = (taus[0] - taus[1]) / (2 * eps * J)
        out[:, b] = [d[_VI[a], _VJ[a]] for a in range(6)]
    return out


def _tangent_error(material: Umat, F, G, dtime) -> float:
    _, ddsdde, _, _, pnewdt = material(F, G, dtime)
    assert pnewdt == 1.0
    difference = _jaumann_difference(material, F, G, dtime, 1e-6)
    return float(np.abs(difference - ddsdde).max() / np.abs(ddsdde).max())


# ------------------------------------------------------------------------------------------ stress
@pytest.mark.parametrize("energy", list(ENERGIES))
@pytest.mark.parametrize("law", ["prescribed", "cauchy"])
def test_umat_stress_is_the_cauchy_stress_of_a_equal_f_g_inverse(libraries, energy, law) -> None:
    values = _props(energy, law)
    material = Umat(libraries(energy, law), values)
    psi = _numeric_energy(energy, values[len(ENERGIES[energy][1])])
    rng = np.random.default_rng(23)
    for _ in range(5):
        F, G = _draw(rng)
        T, _, G_new, sse, pnewdt = material(F, G, 0.2)
        assert pnewdt == 1.0
        if law == "prescribed":
            np.testing.assert_array_equal(G_new, G)  # STATEV(1:9) unchanged
        A = F @ np.linalg.inv(G_new)
        reference = _complex_step_cauchy(psi, A)
        assert np.abs(T - reference).max() <= 1e-12 * np.abs(reference).max()
        assert abs(sse - np.linalg.det(G_new) * psi(A)) <= 1e-12 * abs(sse) + 1e-14


@pytest.mark.parametrize("energy", list(ENERGIES))
def test_umat_stress_at_det_a_one_is_morphosyms_cauchy_stress(libraries, energy) -> None:
    """At det A = 1 the volumetric part vanishes: T is (1.48)'s T with p = the mean of its rest."""
    W, values = ENERGIES[energy]
    from morphosym.export._kinematics import constants

    material = Umat(libraries(energy, "prescribed"), _props(energy, "prescribed"))
    rng = np.random.default_rng(5)
    numeric = W.subs(dict(zip(constants(W), values, strict=True)))
    for _ in range(3):
        A = np.eye(3) + 0.2 * rng.standard_normal((3, 3))
        A /= np.cbrt(np.linalg.det(A))
        G = np.eye(3) + 0.1 * rng.standard_normal((3, 3))
        T = material(A @ G, G)[0]
        symbolic, p = constitutive.cauchy_stress(numeric, sp.Matrix(A))
        rest = np.array(symbolic.subs(p, 0).evalf(30), dtype=float)
        reference = rest - np.trace(rest) / 3 * np.eye(3)
        assert np.abs(T - reference).max() <= 1e-12 * np.abs(reference).max()


# ----------------------------------------------------------------------------------------- tangent
@pytest.mark.parametrize("energy", list(ENERGIES))
@pytest.mark.parametrize("law", ["prescribed", "cauchy", "eshelby"])
def test_ddsdde_is_the_jaumann_difference_of_the_kirchhoff_stress(libraries, energy, law) -> None:
    if law == "eshelby" and energy not in ("neo-hookean", "user"):
        pytest.skip("the Eshelby law's tangent: two energies suffice")
    material = Umat(libraries(energy, law), _props(energy, law))
    rng = np.random.default_rng(11)
    for _ in range(2):
        F, G = _draw(rng)
        # central differences at ε = 1e-6: truncation ~ε², rounding ~1e-16/ε, the local Newton's 1e-13/ε
        assert _tangent_error(material, F, G, 0.5) < 1e-6


@pytest.mark.parametrize("mutant", ["jaumann", "growth"])
def test_a_dropped_term_fails_the_tangent_test(libraries, mutant) -> None:
    """The test of the tangent can fail: a UMAT without the Jaumann term D τ + τ D (the classic
    error: the Truesdell rate's tangent), or without growth's algorithmic part, does."""
    rng = np.random.default_rng(11)
    F, G = _draw(rng)
    correct = Umat(libraries("neo-hookean", "cauchy"), _props("neo-hookean", "cauchy"))
    wrong = Umat(libraries("neo-hookean", "cauchy", mutant), _props("neo-hookean", "cauchy"))
    assert _tangent_error(correct, F, G, 0.5) < 1e-6
    assert _tangent_error(wrong, F, G, 0.5) > 1e-2
    np.testing.assert_array_equal(correct(F, G, 0.5)[0], wrong(F, G, 0.5)[0])  # same stress


# ---------------------------------------------------------------------------------- growth update
def test_growth_update_reaches_the_homeostasis_of_1_50a(libraries) -> None:
    """Displacement control with K = k e1⊗e1: g∞ = λ/α*(t*) of (1.50a), with Newton's quadratic
    convergence of the traction-free conditions on the UMAT's own tangent."""
    mu, k, target, stretch = 1.3, 0.8, 0.4, 1.2
    material = Umat(libraries("neo-hookean", "cauchy"), (mu, 1e6 * mu, k, target, 1.0, 0.0, 0.0))
    end = 40 / (k * mu)
    g, norms = uniaxial_point(material, "displacement", stretch, dtime=end / 40, steps=40)
    closed = float(chapter["1.50a"].twin(**{"lambda": stretch}, sigma_star=target, mu=mu))
    assert abs(g[-1] / closed - 1) < 1e-6
    first = norms[0]  # quadratic: each residual at most a constant times the square of the last
    assert all(b <= 10 * a**2 for a, b in itertools.pairwise(first[:3])), first


def test_growth_update_follows_1_50c_at_first_order(libraries) -> None:
    """Load control: backward Euler's g(t) → g₀ e^{k(σ − t*)t} of (1.50c) at first order in Δt;
    its Richardson extrapolation is the closed form to the second-order remainder."""
    mu, k, target, load, g0, end = 1.0, 0.8, 0.4, 0.9, 1.1, 2.0
    material = Umat(libraries("neo-hookean", "cauchy"), (mu, 1e4 * mu, k, target, 1.0, 0.0, 0.0))
    closed = float(chapter["1.50c"].twin(gamma_0=g0, k=k, sigma=load, sigma_star=target, t=end))
    finals = [uniaxial_point(material, "load", load, dtime=end / n, steps=n, g0=g0)[0][-1] for n in (50, 100)]
    errors = [abs(x / closed - 1) for x in finals]
    assert 1.9 < errors[0] / errors[1] < 2.1  # first order, observed
    assert abs((2 * finals[1] - finals[0]) / closed - 1) < 1e-4


def test_eshelby_update_follows_1_51e_at_first_order(libraries) -> None:
    """The Eshelby law under load (K = k e1⊗e1): backward Euler's g(t) → g₀ e^{k_E (e(α) − e*) t} of
    (1.51e), α fixed by the load (from (1.2b)); E = Ψ 1 − C S is W − T11 on the uniaxial path."""
    from morphosym.rod import neo_hookean_stretch

    mu, k, target, load, g0, end = 1.0, -0.6, -0.1, 0.5, 1.2, 1.5
    material = Umat(libraries("neo-hookean", "eshelby"), (mu, 1e6 * mu, k, target, 1.0, 0.0, 0.0))
    alpha = neo_hookean_stretch(load, mu)
    closed = float(chapter["1.51e"].twin(gamma_0=g0, k_E=k, mu=mu, alpha=alpha, e_star=target, t=end))
    finals = [uniaxial_point(material, "load", load, dtime=end / n, steps=n, g0=g0)[0][-1] for n in (50, 100)]
    errors = [abs(x / closed - 1) for x in finals]
    assert 1.9 < errors[0] / errors[1] < 2.1
    assert abs((2 * finals[1] - finals[0]) / closed - 1) < 1e-4


def test_the_growth_laws_move_g_and_a_zero_time_step_does_not(libraries) -> None:
    F, G = _draw(np.random.default_rng(3))
    for law in ("cauchy", "eshelby"):
        material = Umat(libraries("neo-hookean", law), _props("neo-hookean", law))
        assert np.abs(material(F, G, 0.5)[2] - G).max() > 1e-3
        np.testing.assert_array_equal(material(F, G, 0.0)[2], G)


def test_generated_source_does_not_depend_on_the_hash_seed() -> None:
    """The same bytes in another process with another hash seed (SymPy's sets iterate in hash order)."""
    import hashlib
    import os
    import subprocess
    import sys

    code = (
        "import hashlib; from morphosym.export import umat, ufl; "
        "from morphosym.constitutive import parse_energy; "
        f"W = parse_energy({_USER!r}); "
        "print(hashlib.sha256((umat(W, 'cauchy') + ufl(W, 'eshelby', api='basix')).encode()).hexdigest())"
    )
    W = constitutive.parse_energy(_USER)
    from morphosym.export import ufl

    here = hashlib.sha256((umat(W, "cauchy") + ufl(W, "eshelby", api="basix")).encode()).hexdigest()
    seed = "12345" if os.environ.get("PYTHONHASHSEED") != "12345" else "54321"
    there = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        check=True,
        env={**os.environ, "PYTHONHASHSEED": seed},
    ).stdout.strip()
    assert there == here


# ------------------------------------------------------------------------------- names and output
def test_props_order_is_the_one_the_issue_pins() -> None:
    assert props(constitutive.neo_hookean(), "prescribed") == ("mu", "K")
    assert props(constitutive.neo_hookean(), "cauchy") == ("mu", "K", "k", "t*")
    assert props(constitutive.gent(), "eshelby") == ("mu", "J_m", "K", "k", "e*")
    assert props(constitutive.mooney_rivlin(), "prescribed") == ("C1", "C2", "K")
    assert props(constitutive.parse_energy(_USER), "cauchy") == ("c1", "c2", "c3", "K", "k", "t*")


def test_generated_source_is_deterministic_and_names_its_conventions() -> None:
    W = constitutive.parse_energy(_USER)
    first, second = umat(W, "cauchy"), umat(constitutive.parse_energy(_USER), "cauchy")
    assert first == second
    assert umat(W, "eshelby") != first
    phrases = ("J**(-2/3) I1", "K/2 (J - 1)**2", "11 22 33 12 13 23", "Jaumann", "STATEV(1:9) = G row-major")
    for phrase in phrases:
        assert phrase in first
    assert "MUTANT" not in first


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: umat(constitutive.neo_hookean(), "taber"), "'law'"),
        (lambda: umat("mu/2*(I1 - 3)", "cauchy"), "'W'"),
        (lambda: umat(constitutive.neo_hookean(), "cauchy", _mutant="x"), "'_mutant'"),
        (lambda: props(constitutive.neo_hookean(), "none"), "'law'"),
    ],
)
def test_bad_input_names_the_parameter(call, message) -> None:
    with pytest.raises(ValueError, match=message):
        call()


# ------------------------------------------------------------------------------------------ the CLI
def test_cli_writes_the_umat_and_ufl_the_issue_names(tmp_path, capsys) -> None:
    from morphosym.cli import main

    target = tmp_path / "umat.f90"
    assert main(["export", "umat", "--energy", "neo-hookean", "--law", "cauchy", "--out", str(target)]) == 0
    assert target.read_text() == umat(constitutive.neo_hookean(), "cauchy")
    module = tmp_path / "growth_ufl.py"
    argv = ["export", "ufl", "--energy", "neo-hookean", "--law", "cauchy", "--api", "dolfinx-0.5"]
    assert main([*argv, "--out", str(module)]) == 0
    from morphosym.export import ufl

    assert module.read_text() == ufl(constitutive.neo_hookean(), "cauchy", api="dolfinx-0.5")
    assert main(["export", "ufl", "--energy", _USER, "--law", "eshelby", "--api", "basix"]) == 0
    assert "def strain_energy(I1, I2, c1, c2, c3)" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("argv", "named"),
    [
        (["export", "umat", "--law", "taber"], "--law"),
        (["export", "ufl", "--api", "dolfinx-0.9"], "--api"),
        (["export", "umat", "--energy", "__import__('os')"], "--energy"),
        (["export", "umat", "--energy", "mu*(I1 - 3) + K_bulk"], "--energy"),
        (["export", "umat", "--api", "basix"], "--api"),
        (["export", "abaqus"], "target"),
        (["export", "umat", "--out", "/no/such/folder/umat.f90"], "--out"),
    ],
)
def test_cli_bad_option_exits_2_naming_it(argv, named, capsys) -> None:
    from morphosym.cli import main

    assert main(argv) == 2
    assert named in capsys.readouterr().err


def test_report_renders_every_row_with_its_verdict() -> None:
    from morphosym.export._proof import Row
    from morphosym.faces.export_report import TITLE, latex_section, markdown_page

    rows = [
        Row("umat", "walls-neo-hookean", -1.0000001, -1.0, 1e-7, 1e-6, 4, (0.9, 1e-3, 1e-9)),
        Row("basix", "homeostasis", 1.1, 1.0, 0.1, 1e-6, 0, ()),
        Row("dolfinx-0.5", "tube-opening", float("nan"), float("nan"), float("nan"), 4e-3, 0, ()),
    ]
    page, section = markdown_page(rows), latex_section(rows)
    assert page.startswith(f"# {TITLE}") and TITLE in section
    for text in (page, section):
        assert text.count("pass") == 1 and text.count("FAIL") == 1 and "not run" in text
    assert r"\texttt{walls-neo-hookean}" in section and "9.0e-01, 1.0e-03, 1.0e-09" in page


def test_the_proof_says_not_run_where_felupe_is_missing(monkeypatch) -> None:
    """`morphosym build` with `pip install -e .` alone (no felupe) writes the section with 'not run'
    rows instead of failing on an ImportError."""
    import sys

    from morphosym.export._proof import BENCHMARKS, proof

    monkeypatch.setitem(sys.modules, "felupe", None)
    rows = proof(targets=("umat",))
    assert [row.benchmark for row in rows] == list(BENCHMARKS)
    assert all(row.verdict == "not run" for row in rows)
