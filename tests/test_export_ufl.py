"""The generated UFL modules: basix.ufl compiled by ffcx, its kernels called directly on one element
(against the registry's closed form (1.19)). The dolfinx-0.5 module's drivers: tests/test_export_fe.py."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from morphosym import constitutive, rod
from morphosym.export import ufl

pytestmark = pytest.mark.xdist_group("export-fe")


def _load(source: str, folder: Path, name: str):
    path = folder / f"{name}.py"
    path.write_text(source)
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def kernels(tmp_path_factory):
    """The basix module of the neo-Hookean Cauchy law, its residual, Jacobian and update by ffcx."""
    pytest.importorskip("basix")
    jit = pytest.importorskip("ffcx.codegeneration.jit")
    cffi = pytest.importorskip("cffi")
    folder = tmp_path_factory.mktemp("ufl")
    module = _load(ufl(constitutive.neo_hookean(), "cauchy", api="basix"), folder, "growth_basix")
    forms = module.forms()
    compiled, _, _ = jit.compile_forms([forms["residual"], forms["jacobian"]], cache_dir=folder / "ffcx")
    expressions, _, _ = jit.compile_expressions(
        [(forms["update"], forms["points"])], cache_dir=folder / "ffcx"
    )
    return compiled, expressions[0], cffi.FFI()


_X = np.array([[i & 1, (i >> 1) & 1, (i >> 2) & 1] for i in range(8)], dtype=float)  # basix's hex order


def _call(kernel, ffi, size, w, c, coordinates):
    out = np.zeros(size)
    kernel(
        ffi.cast("double *", out.ctypes.data),
        ffi.cast("double *", w.ctypes.data),
        ffi.cast("double *", c.ctypes.data),
        ffi.cast("double *", coordinates.ctypes.data),
        ffi.NULL,
        ffi.NULL,
        ffi.NULL,
    )
    return out


def _walls_state(g: float):
    """G = diag(g, 1, 1), A = diag(1/g, √g, √g) (det A = 1: the walls' axial stretch 1/g, 1.19)."""
    A = np.diag([1 / g, g**0.5, g**0.5])
    G = np.diag([g, 1.0, 1.0])
    return A @ G, G


def test_basix_residual_kernel_gives_the_walls_closed_form_on_one_element(kernels) -> None:
    """R_a = P ∫ ∇φ_a dx on the unit cube (∫ ∂_J φ_a = ±1/4), with T from (1.19): at det A = 1 the
    volumetric part vanishes, T is deviatoric and T11 − T22 = σ(t) of (1.19), t = g − 1."""
    compiled, _, ffi = kernels
    g, mu = 1.5, 1.3
    F, G = _walls_state(g)
    w = np.concatenate([(_X @ (F - np.eye(3)).T).reshape(-1), np.tile(G.reshape(9), 8)])
    c = np.array([mu, 1e3 * mu])  # the constants the residual uses: µ, K
    coordinates = _X.reshape(-1).copy()
    R = _call(compiled[0].form_integrals[0].tabulate_tensor_float64, ffi, 24, w, c, coordinates).reshape(8, 3)
    sigma = rod.walls_stress(g - 1, "neo-hookean", mu)
    T = np.diag([2 * sigma / 3, -sigma / 3, -sigma / 3])
    P = np.linalg.det(F) * T @ np.linalg.inv(F).T
    reference = (np.where(_X > 0.5, 1.0, -1.0) / 4) @ P.T
    assert np.abs(R - reference).max() <= 1e-12 * np.abs(reference).max()
    # the Jacobian kernel is the derivative of the residual kernel (central differences)
    Jm = _call(compiled[1].form_integrals[0].tabulate_tensor_float64, ffi, 576, w, c, coordinates)
    Jm = Jm.reshape(24, 24)
    eps = 1e-6
    for column in (0, 5, 13, 22):
        up, down = w.copy(), w.copy()
        up[column] += eps
        down[column] -= eps
        kernel = compiled[0].form_integrals[0].tabulate_tensor_float64
        difference = _call(kernel, ffi, 24, up, c, coordinates) - _call(kernel, ffi, 24, down, c, coordinates)
        assert np.abs(difference / (2 * eps) - Jm[:, column]).max() < 1e-6 * np.abs(Jm).max()


def test_basix_growth_update_kernel_is_backward_euler_with_the_closed_form_stress(kernels) -> None:
    """K = k e1⊗e1: G11 ← g / (1 − Δt k (T11 − t*)), T11 = 2σ/3 at det A = 1 with σ from (1.19)."""
    _, expression, ffi = kernels
    g, mu, k, target, dt = 1.5, 1.3, 0.7, 0.2, 0.3
    F, G = _walls_state(g)
    w = np.concatenate([(_X @ (F - np.eye(3)).T).reshape(-1), np.tile(G.reshape(9), 8)])
    # the constants in creation order: µ, K, k, t*, m1, m2, m3, then Δt
    c = np.array([mu, 1e3 * mu, k, target, 1.0, 0.0, 0.0, dt])
    out = _call(expression.tabulate_tensor_float64, ffi, 72, w, c, _X.reshape(-1).copy())
    sigma = rod.walls_stress(g - 1, "neo-hookean", mu)
    expected = G.copy()
    expected[0, 0] = g / (1 - dt * k * (2 * sigma / 3 - target))
    assert out.size == 72  # nine entries at each of the eight quadrature points
    assert np.abs(out.reshape(-1, 9) - expected.reshape(9)).max() <= 1e-12 * g


def test_basix_driver_solves_the_rod_between_walls(tmp_path) -> None:
    """The basix module's walls(): its ffcx kernels assembled in numpy on four hexahedra, Newton from
    u = 0, against (1.19) with K = 1e6 µ (the nearly incompressible part leaves about 1e-7)."""
    pytest.importorskip("basix")
    pytest.importorskip("ffcx.codegeneration.jit")
    W = constitutive.mooney_rivlin(0.7, 0.2)
    module = _load(ufl(W, "prescribed", api="basix"), tmp_path, "growth_walls")
    g = 1.4
    assert module.CONSTANTS == ()  # W's constants are numbers here: the driver's constants are (K,)
    solved = module.walls(g, [1.8e6], cache_dir=tmp_path / "ffcx")  # K = 1e6 µ, µ = 2(C1 + C2)
    sigma = rod.walls_stress(g - 1, W)
    for value in solved["T11"]:
        assert value == pytest.approx(sigma, rel=1e-6)
    assert max(abs(t) for t in solved["T22"]) < 1e-6 * abs(sigma)  # the lateral faces are free
    residuals = solved["residuals"]
    assert residuals[-1] <= 1e-11 and solved["iterations"] <= 8
    assert residuals[-1] < residuals[-2] ** 1.5  # Newton's quadratic convergence at the end
    with pytest.raises(ValueError, match="constants must be 1 numbers, K"):
        module.walls(g, [0.7, 0.2, 1.8e6])
    with pytest.raises(ValueError, match="g and K must be > 0"):
        module.walls(-1.0, [1.8e6])


def test_ufl_sources_are_deterministic_and_validated() -> None:
    W = constitutive.parse_energy("c1*(I1 - 3) + c2*log(I2/3)")
    assert ufl(W, "eshelby", api="basix") == ufl(W, "eshelby", api="basix")
    assert "ufl.ln(" in ufl(W, "prescribed", api="dolfinx-0.5")
    with pytest.raises(ValueError, match="'api'"):
        ufl(W, "cauchy", api="dolfinx-0.9")
    with pytest.raises(ValueError, match="'law'"):
        ufl(W, "taber")
