"""The proof table of the generated codes: each target on each benchmark against the registry's
closed forms, at the tolerances of ``morphosym fe`` (1.19, 1.50a, 1.50c).

Targets: the UMAT inside felupe (compiled by gfortran), the dolfinx-0.5 module's drivers (run by
Debian's /usr/bin/python3) and the basix.ufl module's kernels (compiled by ffcx, one element).
A target whose tools are missing is reported as such, not as a pass.
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

TARGETS = ("umat", "dolfinx-0.5", "basix")
BENCHMARKS = (
    "walls-neo-hookean",
    "walls-mooney-rivlin",
    "homeostasis",
    "load-control",
    "tube-residual",
    "tube-opening",
)
#: K/µ of every run: the incompressible limit to 1e-7, as the finest K of ``morphosym fe``
BULK = 1e6
DEBIAN_PYTHON = "/usr/bin/python3"

#: the homeostasis run: λ = 1, t* = −0.3µ, k µ = 1, backward Euler steps of 1/(kµ) to t = 40/(kµ)
HOMEOSTASIS = {"target": -0.3, "dt": 1.0, "steps": 40}
#: the load-control run: σ = 0.5µ, t* = 0.2µ, T = 1/(kµ); backward Euler (first order) at two step
#: counts, extrapolated (Richardson) to second order
LOAD = {"load": 0.5, "target": 0.2, "time": 1.0, "steps": (32, 64)}


@dataclass(frozen=True)
class Row:
    """One target on one benchmark."""

    target: str
    benchmark: str
    value: float
    closed: float
    error: float
    tolerance: float
    iterations: int
    residuals: tuple[float, ...]
    note: str = ""

    @property
    def verdict(self) -> str:
        if math.isnan(self.error):
            return "not run"
        return "pass" if self.error <= self.tolerance else "FAIL"

    def cells(self) -> list[str]:
        def number(x: float) -> str:
            return "–" if math.isnan(x) else f"{x:.10g}"

        residuals = ", ".join(f"{r:.1e}" for r in self.residuals) or "–"
        return [
            self.target,
            self.benchmark,
            number(self.value),
            number(self.closed),
            "–" if math.isnan(self.error) else f"{self.error:.1e}",
            f"{self.tolerance:.0e}",
            str(self.iterations) if self.iterations else "–",
            residuals,
            self.verdict,
            self.note,
        ]


HEADER = (
    "target",
    "benchmark",
    "value",
    "closed form",
    "rel. error",
    "tolerance",
    "Newton its",
    "residuals (one step)",
    "verdict",
    "note",
)


def _closed() -> dict[str, float]:
    from .. import rod
    from .._derivation import chapter
    from ..theory.constitutive import mooney_rivlin

    return {
        "walls-neo-hookean": float(chapter["1.19"].twin(t=0.5, mu=1.0)),
        "walls-mooney-rivlin": float(rod.walls_stress(0.5, mooney_rivlin(0.4, 0.1))),
        "homeostasis": float(
            chapter["1.50a"].twin(**{"lambda": 1.0}, sigma_star=HOMEOSTASIS["target"], mu=1.0)
        ),
        "load-control": float(
            chapter["1.50c"].twin(gamma_0=1.0, k=1.0, sigma=LOAD["load"], sigma_star=LOAD["target"], t=1.0)
        ),
    }


def _tolerances() -> dict[str, float]:
    from ..fe import TOLERANCES

    return dict(TOLERANCES)


def _row(
    target: str,
    name: str,
    value: float,
    closed: float,
    iterations: int = 0,
    residuals: Sequence[float] = (),
    note: str = "",
) -> Row:
    return Row(
        target,
        name,
        value,
        closed,
        abs(value / closed - 1),
        _tolerances()[name],
        iterations,
        tuple(residuals),
        note,
    )


def _skipped(target: str, name: str, note: str) -> Row:
    return Row(target, name, float("nan"), float("nan"), float("nan"), _tolerances()[name], 0, (), note)


def umat_rows(folder: Path | None = None) -> list[Row]:
    """The UMAT as a felupe user material on the rod benchmarks (growth inside the UMAT)."""
    from ..theory.constitutive import mooney_rivlin, neo_hookean
    from ._felupe import umat_homeostasis, umat_load_control, umat_walls
    from ._harness import Umat, compile_umat
    from ._umat import umat

    if shutil.which("gfortran") is None:
        return [_skipped("umat", name, "not run: gfortran missing") for name in BENCHMARKS]
    closed = _closed()
    prescribed = Umat(compile_umat(umat(neo_hookean(), "prescribed"), folder), (1.0, BULK))
    rows = []
    run = umat_walls(prescribed, 1.5, BULK, cells=(5, 3, 3))
    rows.append(
        _row(
            "umat",
            "walls-neo-hookean",
            run.value,
            closed["walls-neo-hookean"],
            run.iterations,
            run.norms[-1],
            "felupe, G in STATEV",
        )
    )
    mooney = Umat(compile_umat(umat(mooney_rivlin(), "prescribed"), folder), (0.4, 0.1, BULK))
    run = umat_walls(mooney, 1.5, BULK, cells=(5, 3, 3))
    rows.append(
        _row(
            "umat",
            "walls-mooney-rivlin",
            run.value,
            closed["walls-mooney-rivlin"],
            run.iterations,
            run.norms[-1],
            "PROPS = (C1, C2, K)",
        )
    )
    library = compile_umat(umat(neo_hookean(), "cauchy"), folder)
    law = Umat(library, (1.0, BULK, 1.0, HOMEOSTASIS["target"], 1.0, 0.0, 0.0))
    run = umat_homeostasis(law, HOMEOSTASIS["dt"], HOMEOSTASIS["steps"], BULK)
    rows.append(
        _row(
            "umat",
            "homeostasis",
            run.value,
            closed["homeostasis"],
            run.iterations,
            run.norms[0],
            "backward Euler in the UMAT, Δt = 1/(kµ)",
        )
    )
    law = Umat(library, (1.0, BULK, 1.0, LOAD["target"], 1.0, 0.0, 0.0))
    coarse, fine = (umat_load_control(law, LOAD["load"], LOAD["time"], n, BULK) for n in LOAD["steps"])
    extrapolated = 2 * fine.value - coarse.value
    errors = [abs(run.value / closed["load-control"] - 1) for run in (coarse, fine)]
    order = math.log2(errors[0] / errors[1])
    rows.append(
        _row(
            "umat",
            "load-control",
            extrapolated,
            closed["load-control"],
            fine.iterations,
            fine.norms[1],
            f"Richardson of {LOAD['steps']} BE steps (order {order:.2f})",
        )
    )
    rows += _tube_rows(folder)
    return rows


#: cells across the wall of the tube runs: the two finest of ``morphosym fe``'s mesh study (``fe.RADIAL``),
#: for its limit h → 0 (Richardson, second order)
RADIAL = (16, 32)
#: the K study of the tube runs, as ``morphosym fe``'s: K = 1e5 and 1e6 (= BULK) on 8 cells across
#: (``fe.RADIAL[1]``), for the limit K → ∞ (first order in 1/K)
K_STUDY = (1e5, BULK)
K_RADIAL = 8


@dataclass(frozen=True)
class TubeLimit:
    """A tube benchmark's limit h → 0, K → ∞ of the signed relative error, as ``fe._ring_benchmark``
    takes it: Richardson in h from the two finest meshes (second order) plus the 1/K part left at
    K = 1e6, from K = 1e5 and 1e6 on one coarser mesh (first order)."""

    value: float  # the closed form at the finest mesh times (1 + the limit)
    closed: float  # the closed form at the finest mesh
    limit: float  # the signed relative error of the limit
    in_h: float  # its part h → 0
    in_k: float  # its part K → ∞ (the 1/K part left at K = 1e6, subtracted)
    signed: tuple[float, ...]  # the signed relative error on each mesh of RADIAL at K = 1e6

    @classmethod
    def of(cls, meshes: Sequence[tuple[float, float]], bulks: Sequence[float], on_mesh: float) -> TubeLimit:
        """``meshes``: (FE value, closed form at that mesh) at ``RADIAL`` and K = 1e6; ``bulks``: the
        FE values at ``K_STUDY`` on ``K_RADIAL`` cells; ``on_mesh``: the closed form there."""
        signed = tuple(value / closed - 1 for value, closed in meshes)
        in_h = signed[-1] + (signed[-1] - signed[-2]) / 3.0  # e(h) = c h² + …: the limit h → 0
        # e(K) = c/K + …: the rest left at the larger K (the h part cancels in the difference)
        in_k = -(bulks[0] - bulks[1]) / (K_STUDY[1] / K_STUDY[0] - 1) / on_mesh
        closed = meshes[-1][1]
        limit = in_h + in_k
        return cls(closed * (1 + limit), closed, limit, in_h, in_k, signed)

    @property
    def order(self) -> float:
        """The observed order in h between the two meshes (the cells' size halves)."""
        return math.log2(abs(self.signed[-2] / self.signed[-1]))

    def note(self, form: str) -> str:
        errors = ", ".join(f"{abs(e):.1e}" for e in self.signed)
        return (
            f"{form}; h → 0 from {RADIAL[0]} and {RADIAL[1]} cells (Richardson, second order; errors there "
            f"{errors}), 1/K from K = 1e5 and 1e6 on {K_RADIAL} ({abs(self.in_k):.1e})"
        )


def _tube_row(target: str, name: str, limit: TubeLimit, iterations: int, residuals, note: str) -> Row:
    return Row(
        target,
        name,
        limit.value,
        limit.closed,
        abs(limit.limit),
        _tolerances()[name],
        iterations,
        tuple(residuals),
        limit.note(note),
    )


def _tube_rows(folder: Path | None) -> list[Row]:
    """The tube benchmarks with the UMAT's isochoric part in felupe's mixed form (T.3, T.7), on their
    limit h → 0, K → ∞ as ``morphosym fe`` judges them."""
    from .. import tube
    from ..fe import TUBE
    from ..theory.constitutive import neo_hookean
    from ._felupe import umat_ring
    from ._harness import Umat, compile_umat
    from ._umat import umat

    material = Umat(compile_umat(umat(neo_hookean(), "prescribed"), folder), (1.0, 0.0))
    closed = tube.bilayer(**TUBE)  # type: ignore[arg-type]

    def run(bulk: float, radial: int, opened: bool) -> tuple[float, float, tuple]:
        tube_ = dict(TUBE, bulk=bulk, radial=radial, opened=opened)
        solution, norms = umat_ring(material, **tube_)  # type: ignore[arg-type]
        if opened:
            return 2 * math.pi * (1 - solution.kappa), closed.opening_angle(), norms
        # the innermost row of cells: its mean hoop stress against T.3 at its mean current radius
        row = solution.row == 0
        radius = float(np.mean(solution.radius[row]))
        return float(np.mean(solution.hoop[row])), float(closed.stress(radius)[1]), norms

    rows = []
    for name, opened, note in (
        ("tube-residual", False, "isochoric UMAT (K = 0) in felupe's mixed form, its K = 1e6"),
        ("tube-opening", True, "half ring cut at Θ = π"),
    ):
        meshes = [run(BULK, radial, opened) for radial in RADIAL]
        study = [run(bulk, K_RADIAL, opened) for bulk in K_STUDY]
        limit = TubeLimit.of([m[:2] for m in meshes], [s[0] for s in study], study[-1][1])
        norms = meshes[-1][2]  # the finest run's
        rows.append(_tube_row("umat", name, limit, max(len(n) for n in norms), norms[-1], note))
    return rows


def dolfinx_available() -> bool:
    """Whether Debian's /usr/bin/python3 imports dolfinx (python3-dolfinx, 0.5)."""
    if not Path(DEBIAN_PYTHON).exists():
        return False
    return subprocess.run([DEBIAN_PYTHON, "-c", "import dolfinx"], capture_output=True).returncode == 0


def run_dolfinx(source: str, driver: str, arguments: dict, folder: Path) -> list:
    """Run a generated dolfinx-0.5 module's driver under /usr/bin/python3; its JSON result."""
    path = folder / "growth_ufl.py"
    path.write_text(source)
    result = subprocess.run(
        [DEBIAN_PYTHON, str(path), driver, json.dumps(arguments)],
        capture_output=True,
        text=True,
        cwd=folder,
        timeout=600,
        check=True,
    )
    return json.loads(result.stdout.strip().splitlines()[-1])


def dolfinx_rows(folder: Path | None = None) -> list[Row]:
    """The dolfinx-0.5 module's drivers on the rod benchmarks."""
    from ..theory.constitutive import mooney_rivlin, neo_hookean
    from ._ufl import ufl

    if not dolfinx_available():
        return [_skipped("dolfinx-0.5", name, "not run: python3-dolfinx missing") for name in BENCHMARKS]
    where = Path(folder or tempfile.mkdtemp(prefix="morphosym-dolfinx-"))
    where.mkdir(parents=True, exist_ok=True)
    closed = _closed()
    rows = []
    prescribed = ufl(neo_hookean(), "prescribed", api="dolfinx-0.5")
    value, its = run_dolfinx(prescribed, "walls", {"g": 1.5, "constants": [1.0, BULK]}, where)
    rows.append(_row("dolfinx-0.5", "walls-neo-hookean", value, closed["walls-neo-hookean"], its))
    mooney = ufl(mooney_rivlin(), "prescribed", api="dolfinx-0.5")
    value, its = run_dolfinx(mooney, "walls", {"g": 1.5, "constants": [0.4, 0.1, BULK]}, where)
    rows.append(_row("dolfinx-0.5", "walls-mooney-rivlin", value, closed["walls-mooney-rivlin"], its))
    law = ufl(neo_hookean(), "cauchy", api="dolfinx-0.5")
    constants = [1.0, BULK, 1.0, HOMEOSTASIS["target"], 1.0, 0.0, 0.0]
    value, its = run_dolfinx(
        law,
        "homeostasis",
        {"constants": constants, "dt": HOMEOSTASIS["dt"], "steps": HOMEOSTASIS["steps"]},
        where,
    )
    rows.append(
        _row(
            "dolfinx-0.5",
            "homeostasis",
            value,
            closed["homeostasis"],
            its,
            note="u and per-cell G in one Newton",
        )
    )
    constants = [1.0, BULK, 1.0, LOAD["target"], 1.0, 0.0, 0.0]
    values = []
    for steps in LOAD["steps"]:
        value, its = run_dolfinx(
            law,
            "load-control",
            {"load": LOAD["load"], "constants": constants, "time": LOAD["time"], "steps": steps},
            where,
        )
        values.append(value)
    rows.append(
        _row(
            "dolfinx-0.5",
            "load-control",
            2 * values[1] - values[0],
            closed["load-control"],
            its,
            note=f"Richardson of {LOAD['steps']} BE steps",
        )
    )
    rows += _dolfinx_tube_rows(where)
    return rows


def ring_arguments(radial: int, opened: bool, bulk: float = BULK) -> dict:
    """The dolfinx-0.5 module's ``ring`` driver on ``fe.TUBE``, in units of the larger modulus."""
    from ..fe import TUBE

    scale = max(TUBE["mu_inner"], TUBE["mu_outer"])
    return {
        "A": TUBE["A"],
        "H": TUBE["H"],
        "B": TUBE["B"],
        "inner": list(TUBE["inner"]),
        "outer": list(TUBE["outer"]),
        "constants_inner": [TUBE["mu_inner"] / scale, bulk / scale],
        "constants_outer": [TUBE["mu_outer"] / scale, bulk / scale],
        "radial": radial,
        "opened": opened,
    }


def dolfinx_tube(source: str, opened: bool, where: Path) -> tuple[TubeLimit, int]:
    """The module's ``ring`` driver on a tube benchmark (T.3 intact, T.7 opened) at ``RADIAL`` and
    ``K_STUDY``: its limit h → 0, K → ∞, and the most Newton iterations of the finest run."""
    from .. import tube
    from ..fe import TUBE

    closed = tube.bilayer(**TUBE)  # type: ignore[arg-type]
    scale = max(TUBE["mu_inner"], TUBE["mu_outer"])

    def run(bulk: float, radial: int) -> tuple[float, float, int]:
        hoop, radius, kappa, its = run_dolfinx(source, "ring", ring_arguments(radial, opened, bulk), where)
        if opened:
            return 2 * math.pi * (1 - kappa), closed.opening_angle(), its
        return scale * hoop, float(closed.stress(radius)[1]), its

    meshes = [run(BULK, radial) for radial in RADIAL]
    study = [run(bulk, K_RADIAL) for bulk in K_STUDY]
    return TubeLimit.of([m[:2] for m in meshes], [s[0] for s in study], study[-1][1]), meshes[-1][2]


def _dolfinx_tube_rows(where: Path) -> list[Row]:
    """The tube on dolfinx 0.5: the module's ``ring`` driver, u and a pressure per cell (T.3, T.7), on
    their limit h → 0, K → ∞ as ``morphosym fe`` judges them."""
    from ..theory.constitutive import neo_hookean
    from ._ufl import ufl

    source = ufl(neo_hookean(), "prescribed", api="dolfinx-0.5")
    rows = []
    for name, opened, note in (
        ("tube-residual", False, "(u, p) form, p per cell, K = 1e6"),
        ("tube-opening", True, "half ring cut at Θ = π"),
    ):
        limit, its = dolfinx_tube(source, opened, where)
        rows.append(_tube_row("dolfinx-0.5", name, limit, its, (), note))
    return rows


def basix_rows(folder: Path | None = None) -> list[Row]:
    """The basix.ufl module compiled by ffcx: the residual kernel on one element against (1.19), and
    the module's own driver, walls(), solving the rod between walls by Newton's method."""
    from ..theory.constitutive import neo_hookean
    from ._ufl import ufl

    try:
        import cffi
        import ffcx.codegeneration.jit as jit
    except ImportError:
        return [_skipped("basix", "walls-neo-hookean", "not run: pip install -e '.[codegen]'")]
    from .. import rod

    where = Path(folder or tempfile.mkdtemp(prefix="morphosym-basix-"))
    where.mkdir(parents=True, exist_ok=True)
    module = _load(ufl(neo_hookean(), "prescribed", api="basix"), where / "growth_basix.py")
    forms = module.forms()
    compiled, _, _ = jit.compile_forms([forms["residual"]], cache_dir=where / "ffcx")
    g, mu = 1.5, 1.0
    R, reference = element_residual(compiled[0], cffi.FFI(), g, mu, 1e3 * mu)
    sigma = rod.walls_stress(g - 1, "neo-hookean", mu)
    error = float(np.abs(R - reference).max() / np.abs(reference).max())
    # the module's own driver: Newton on four hexahedra, the Jacobian kernel UFL's derivative
    solved = module.walls(g, [mu, 1e6 * mu], cache_dir=where / "ffcx")
    worst = max(solved["T11"], key=lambda value: abs(value - sigma))
    return [
        Row(
            "basix",
            "walls-neo-hookean",
            float(R[7, 0]),
            float(reference[7, 0]),
            error,
            1e-12,
            0,
            (),
            f"one hexahedron, residual kernel vs P(σ = {sigma:.6g}) of (1.19)",
        ),
        Row(
            "basix",
            "walls-neo-hookean",
            worst,
            sigma,
            abs(worst / sigma - 1),
            1e-6,
            solved["iterations"],
            tuple(solved["residuals"]),
            "the module's walls(): 4 hexahedra, K = 1e6, assembled in numpy from the ffcx kernels",
        ),
    ]


def _load(source: str, path: Path):  # a module
    import importlib.util

    path.write_text(source)
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)  # type: ignore[arg-type]
    spec.loader.exec_module(module)  # type: ignore[union-attr]
    return module


#: basix's vertex order of the unit hexahedron (x fastest)
HEX = np.array([[i & 1, (i >> 1) & 1, (i >> 2) & 1] for i in range(8)], dtype=float)


def element_residual(form, ffi, g: float, mu: float, bulk: float) -> tuple[np.ndarray, np.ndarray]:
    """The residual kernel on the unit cube at the walls' state, and its closed-form value.

    G = diag(g, 1, 1), A = diag(1/g, √g, √g) (det A = 1: the volumetric part vanishes, T is
    deviatoric with T11 − T22 = σ of (1.19) at t = g − 1), u = (F − 1)X; then R_a = P ∫ ∇φ_a dx
    with ∫ ∂_J φ_a = ±1/4 on the unit cube.
    """
    from .. import rod

    A = np.diag([1 / g, g**0.5, g**0.5])
    G = np.diag([g, 1.0, 1.0])
    F = A @ G
    w = np.concatenate([(HEX @ (F - np.eye(3)).T).reshape(-1), np.tile(G.reshape(9), 8)])
    c = np.array([mu, bulk])
    coordinates = HEX.reshape(-1).copy()
    out = np.zeros(24)
    form.form_integrals[0].tabulate_tensor_float64(
        ffi.cast("double *", out.ctypes.data),
        ffi.cast("double *", w.ctypes.data),
        ffi.cast("double *", c.ctypes.data),
        ffi.cast("double *", coordinates.ctypes.data),
        ffi.NULL,
        ffi.NULL,
        ffi.NULL,
    )
    sigma = rod.walls_stress(g - 1, "neo-hookean", mu)
    T = np.diag([2 * sigma / 3, -sigma / 3, -sigma / 3])
    P = np.linalg.det(F) * T @ np.linalg.inv(F).T
    return out.reshape(8, 3), (np.where(HEX > 0.5, 1.0, -1.0) / 4) @ P.T


def proof(targets: Sequence[str] = TARGETS, progress: Callable[[str], None] | None = None) -> list[Row]:
    """Every target on every benchmark (1.19, 1.50a, 1.50c): the rows of the proof table.

    Parameters
    ----------
    targets : sequence of {"umat", "dolfinx-0.5", "basix"}
        The generated codes to run.
    progress : callable, optional
        Called with each target's name before it runs.

    Returns
    -------
    list of Row
    """
    unknown = [t for t in targets if t not in TARGETS]
    if unknown:
        raise ValueError(f"parameter 'targets' must hold only {', '.join(TARGETS)}; got {unknown[0]!r}")
    runs = {"umat": umat_rows, "dolfinx-0.5": dolfinx_rows, "basix": basix_rows}
    rows: list[Row] = []
    for target in targets:
        if progress is not None:
            progress(target)
        try:
            rows += runs[target]()
        except ImportError as error:  # a target whose FE engine is not installed (felupe: the fe extra)
            rows += [_skipped(target, name, f"not run: {error}") for name in BENCHMARKS]
    return rows


@cache
def recorded() -> tuple[Row, ...]:
    """The proof table of the document and the web book: :func:`proof`, run once and kept (in this
    process, and on disk in morphosym's cache, keyed by the source and by which tools are installed:
    felupe, gfortran, Debian's dolfinx, ffcx), since every build asks for it again."""
    import dataclasses

    from .. import _cache

    tools = (
        _version("felupe"),
        shutil.which("gfortran") is not None,
        dolfinx_available(),
        _version("ffcx"),
    )
    import zlib  # a stable digest (hash() of a string changes from process to process)

    path = _cache.folder() / f"export-proof-{_cache.key()}-{zlib.crc32(repr(tools).encode()):08x}.json"
    try:
        stored = json.loads(path.read_text())
        return tuple(Row(**{**row, "residuals": tuple(row["residuals"])}) for row in stored)
    except (OSError, ValueError, TypeError, KeyError):
        pass
    rows = tuple(proof())
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps([dataclasses.asdict(row) for row in rows]))
    except OSError:
        pass
    return rows


def _version(package: str) -> str:
    from importlib import metadata

    try:
        return metadata.version(package if package != "ffcx" else "fenics-ffcx")
    except metadata.PackageNotFoundError:
        return ""
