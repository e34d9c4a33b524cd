"""The generated UMAT, compiled by gfortran and called through ctypes, against independent references.

The references are never the generated code: the Cauchy stress from complex-step derivatives of
Ψ(A) in numpy and from morphosym's symbolic ``cauchy_stress``; the tangent from central differences
of the Kirchhoff stress under Jaumann perturbations F̂ = F + ε/2 (eₖ⊗eₗ + eₗ⊗eₖ) F; the growth
update from the registry's closed forms (1.50a), (1.50c). Mutants with a dropped term must fail.
Plane strain and axisymmetric elements (NTENS = 4) are held to the 3D call and to the same
independent references; other element types must be refused.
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
#: the entries a plane-strain or axisymmetric F (and G) may carry: F13 = F23 = F31 = F32 = 0
_PLANE = np.array([[1.0, 1.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
#: the NTENS = 4 components 11 22 33 12 among the 3D Voigt order 11 22 33 12 13 23
_PLANE_VOIGT = [0, 1, 2, 3]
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


def _draw(rng: np.random.Generator, size: float = 0.15, plane: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """A deformation F and a growth G near the identity (det near 1: a nearly incompressible body);
    ``plane``: both with F13 = F23 = F31 = F32 = 0 (plane strain, axisymmetric)."""
    mask = _PLANE if plane else np.ones((3, 3))
    F = np.eye(3) + size * rng.standard_normal((3, 3)) * mask
    G = np.eye(3) + size * rng.standard_normal((3, 3)) * mask
    G /= np.cbrt(np.linalg.det(G)) / (1 + 0.1 * rng.uniform(-1, 1))
    F *= np.cbrt(np.linalg.det(G) / np.linalg.det(F)) * (1 + 0.002 * rng.uniform(-1, 1))
    return F, G


def _jaumann_difference(
    material: Umat, F: np.ndarray, G: np.ndarray, dtime: float, eps: float, ntens: int = 6
) -> np.ndarray:
    """(τ(F̂₊) − τ(F̂₋))/(2ε J) under F̂ = F ± ε/2 (eₖ⊗eₗ + eₗ⊗eₖ) F, in Voigt order (the DDSDDE);
    ``ntens`` = 4: kl = 11, 22, 33, 12 only (F̂ stays plane), τ from the NTENS = 4 call's STRESS."""
    J = np.linalg.det(F)
    out = np.zeros((ntens, ntens))
    for b in range(ntens):
        E = np.zeros((3, 3))
        E[_VI[b], _VJ[b]] += 0.5
        E[_VJ[b], _VI[b]] += 0.5
        taus = []
        for sign in (1, -1):
            Fh = F + sign * eps * E @ F
            taus.append(np.linalg.det(Fh) * material(Fh, G, dtime, ntens=ntens)[0])
        d = (taus[0] - taus[1]) / (2 * eps * J)
        out[:, b] = [d[_VI[a], _VJ[a]] for a in range(ntens)]
    return out


def _tangent_error(material: Umat, F, G, dtime, ntens: int = 6) -> float:
    _, ddsdde, _, _, pnewdt = material(F, G, dtime, ntens=ntens)
    assert pnewdt == 1.0
    assert ddsdde.shape == (ntens, ntens)
    difference = _jaumann_difference(material, F, G, dtime, 1e-6, ntens)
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


# ------------------------------------------------------- plane strain and axisymmetric: NTENS = 4
def _voigt(T: np.ndarray) -> np.ndarray:
    """The 3D Voigt vector 11 22 33 12 13 23 of a symmetric 3×3 stress."""
    return np.array([T[_VI[a], _VJ[a]] for a in range(6)])


@pytest.mark.parametrize("energy", ["neo-hookean", "user"])
@pytest.mark.parametrize("law", ["prescribed", "cauchy", "eshelby"])
def test_plane_strain_umat_is_the_3d_umats_11_22_33_12_block(libraries, energy, law) -> None:
    """NDI = 3, NSHR = 1, NTENS = 4 at a plane F and G: STRESS, DDSDDE and STATEV are the 3D call's
    components 11 22 33 12; and the 3D call's 13, 23 stresses and its couplings between those and the
    plane components vanish there, so the four components drop nothing."""
    material = Umat(libraries(energy, law), _props(energy, law))
    rng = np.random.default_rng(29)
    for _ in range(3):
        F, G = _draw(rng, plane=True)
        assert np.linalg.det(F) > 0 and np.linalg.det(G) > 0
        T3, D3, G3, sse3, pnewdt3 = material(F, G, 0.5)
        T4, D4, G4, sse4, pnewdt4 = material(F, G, 0.5, ntens=4)
        assert pnewdt3 == pnewdt4 == 1.0
        assert D4.shape == (4, 4)
        s3, s4 = _voigt(T3), _voigt(T4)
        assert np.abs(s4[_PLANE_VOIGT] - s3[_PLANE_VOIGT]).max() <= 1e-14 * np.abs(s3).max()
        block = D3[np.ix_(_PLANE_VOIGT, _PLANE_VOIGT)]
        assert np.abs(D4 - block).max() <= 1e-14 * np.abs(D3).max()
        np.testing.assert_array_equal(G4, G3)
        assert sse4 == sse3
        # the plane state is closed: no 13, 23 stress, no coupling of the 13, 23 strains, G stays plane
        assert np.abs(s3[4:]).max() <= 1e-14 * np.abs(s3).max()
        assert np.abs(D3[:4, 4:]).max() <= 1e-14 * np.abs(D3).max()
        assert np.abs(D3[4:, :4]).max() <= 1e-14 * np.abs(D3).max()
        assert np.abs(G3 * (1 - _PLANE)).max() <= 1e-14


@pytest.mark.parametrize("energy", ["neo-hookean", "user"])
@pytest.mark.parametrize("law", ["prescribed", "cauchy", "eshelby"])
def test_plane_strain_umat_against_independent_references(libraries, energy, law) -> None:
    """NTENS = 4 alone, never the 3D call: STRESS is the complex-step Cauchy stress of Ψ(A), the new
    G solves backward Euler's step of the law with that stress (or with E = Ψ 1 − Aᵀ ∂Ψ/∂A), and the
    4×4 DDSDDE is the central difference of τ under the in-plane Jaumann perturbations (kl = 11,
    22, 33, 12)."""
    values = _props(energy, law)
    n = len(ENERGIES[energy][1])
    material = Umat(libraries(energy, law), values)
    psi = _numeric_energy(energy, values[n])
    rng = np.random.default_rng(31)
    dtime = 0.5
    for _ in range(2):
        F, G = _draw(rng, plane=True)
        T, _, G_new, sse, pnewdt = material(F, G, dtime, ntens=4)
        assert pnewdt == 1.0
        A = F @ np.linalg.inv(G_new)
        reference = _complex_step_cauchy(psi, A)  # its 13, 23 entries included: those STRESS has not
        assert np.abs(T - reference).max() <= 1e-12 * np.abs(reference).max()
        assert abs(sse - np.linalg.det(G_new) * psi(A)) <= 1e-12 * abs(sse) + 1e-14
        if law == "prescribed":
            np.testing.assert_array_equal(G_new, G)
        else:
            k, star = values[n + 1], values[n + 2]
            if law == "cauchy":
                drive = reference
            else:  # E = Ψ 1 − C S = Ψ 1 − Aᵀ P, P = ∂Ψ/∂A = J_A T A⁻ᵀ
                drive = psi(A) * np.eye(3) - np.linalg.det(A) * A.T @ reference @ np.linalg.inv(A.T)
            residual = G_new - G - dtime * k * (drive - star * np.eye(3)) @ G_new
            assert np.abs(G_new - G).max() > 1e-3  # it grew
            assert np.abs(residual).max() <= 1e-11 * np.abs(G_new).max()
        # central differences at ε = 1e-6, as in the 3D test
        assert _tangent_error(material, F, G, dtime, ntens=4) < 1e-6


@pytest.mark.parametrize(
    ("ntens", "ndi"),
    [(5, 3), (4, 2), (3, 2)],
    ids=["ntens-5", "ntens-4-ndi-2", "plane-stress"],
)
def test_other_element_types_are_refused(libraries, ntens, ndi) -> None:
    """NTENS = 5, NTENS = 4 with NDI = 2 and plane stress (NDI = 2, NSHR = 1) are refused as a short
    NSTATV is: PNEWDT = 0.5 and STRESS, DDSDDE, STATEV and SSE left as they came (zeros and G); the
    same point as a plane-strain element is accepted."""
    material = Umat(libraries("neo-hookean", "cauchy"), _props("neo-hookean", "cauchy"))
    F, G = _draw(np.random.default_rng(37), plane=True)
    T, ddsdde, G_new, sse, pnewdt = material(F, G, 0.5, ntens=4)
    assert pnewdt == 1.0 and np.abs(T).max() > 0 and np.abs(ddsdde).max() > 0
    T, ddsdde, G_new, sse, pnewdt = material(F, G, 0.5, ntens=ntens, ndi=ndi)
    assert pnewdt == 0.5
    assert not T.any() and not ddsdde.any() and sse == 0.0
    np.testing.assert_array_equal(G_new, G)


def test_a_refused_element_type_says_why(libraries) -> None:
    """The refusal's message (gfortran's stdout, written out when the process ends: a subprocess)."""
    import subprocess
    import sys

    library = libraries("neo-hookean", "cauchy")
    values = _props("neo-hookean", "cauchy")
    code = (
        "import numpy as np; from morphosym.export._harness import Umat; "
        f"m = Umat({str(library)!r}, {values!r}); "
        "print('PNEWDT', m(np.eye(3), np.eye(3), 0.5, ntens=4, ndi=2)[4], flush=True)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert "PNEWDT 0.5" in out
    assert "NTENS = 4 with NDI = 3 (plane strain" in out
    assert "plane stress, NDI = 2, is not supported" in out
    got = out.split("got NDI, NSHR, NTENS, NSTATV, NPROPS =")[1].split()
    assert [int(x) for x in got[:5]] == [2, 2, 4, 9, len(values)]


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
    phrases += ("components 11 22 33 12 (NTENS = 4)", "Plane stress (NDI = 2) is not")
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
