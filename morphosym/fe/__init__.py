"""Reference solutions for finite-element growth codes, proven on a real FE engine, felupe (1.18, 1.19,
1.35, 1.50a, 1.50c, T.3, T.7).

Growth enters felupe as a user material: the elastic energy is evaluated at A = F G⁻¹, so that
P = J_G ∂W/∂A G⁻ᵀ with its consistent tangent (:mod:`._engine`), for felupe's nearly incompressible
neo-Hookean, any strain energy W(I1, I2) of :mod:`morphosym.constitutive`, or small-strain Hooke.
Each benchmark builds a mesh, the growth material, boundary conditions and growth stepping, solves
with felupe's Newton solver and compares one quantity with the registry's closed form. Its error is
measured against the bulk modulus (the incompressible limit is approached as 1/K) and against the
mesh size h, so that both convergence orders are observed, not assumed; the homogeneous rod
benchmarks are mesh-exact (the elements represent their solution exactly), the tube's converge in
h. Install with ``pip install -e ".[fe]"``.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Callable
from functools import cache

import numpy as np

from .._derivation import chapter
from ._block import (
    affine_growth,
    free_growth,
    free_stress,
    homeostasis,
    load_control,
    size,
    walls_energy,
    walls_hooke,
    walls_stress,
)
from ._engine import (
    FEMissing,
    NotConverged,
    energy_material,
    felupe,
    grow,
    growth_material,
    growth_mixed,
    growth_tensor,
    small_strain_material,
)
from ._folding import FoldedRing, FoldingOnset, folded_ring, folding_onset
from ._study import Benchmark, mesh_exact, observed_order, study
from ._tube import RingSolution, ring

__all__ = [
    "BENCHMARKS",
    "TOLERANCES",
    "TUBE",
    "Benchmark",
    "FEMissing",
    "FoldedRing",
    "FoldingOnset",
    "NotConverged",
    "RingSolution",
    "affine_growth",
    "energy_material",
    "folded_ring",
    "folding_onset",
    "free_growth",
    "free_stress",
    "grow",
    "growth_material",
    "growth_mixed",
    "growth_tensor",
    "homeostasis",
    "load_control",
    "observed_order",
    "ring",
    "run_benchmark",
    "small_strain_material",
    "walls_energy",
    "walls_hooke",
    "walls_stress",
]

_felupe = felupe  # the name the CLI and the document probe

#: the bulk moduli K/µ of every K study
BULKS = (1e3, 1e4, 1e5, 1e6)
#: the block meshes of the mesh studies (points per direction)
BLOCKS = ((2, 2, 2), (3, 2, 2), (5, 3, 3))
#: the tube's cells across the wall in its mesh studies (K = 1e6: the 1/K part is below 1e-6); the
#: verdict takes the h → 0 limit from the two finest (Richardson, second order)
RADIAL = (4, 8, 16, 32)
#: the tube of the benchmarks: both layers grown, each differently, with different moduli (so that a
#: swap of the layers' growth or moduli is seen)
TUBE = {
    "A": 0.5,
    "H": 0.75,
    "B": 1.0,
    "inner": (1.05, 1.2, 1.0),
    "outer": (1.0, 0.95, 1.1),
    "mu_inner": 1.0,
    "mu_outer": 2.0,
}


def _block_benchmark(
    name: str,
    label: str,
    quantity: str,
    closed: float,
    run: Callable[[float, tuple[int, int, int]], float],
    absolute: bool = False,
) -> Benchmark:
    value, bulks = study(lambda bulk: run(bulk, BLOCKS[-1]), closed, BULKS, absolute=absolute)
    mesh = tuple(
        (size(cells), study(lambda _, c=cells: run(1e4, c), closed, (1.0,), absolute)[1][0][1])
        for cells in BLOCKS
    )
    order = float("nan") if max(e for _, e in bulks) < 1e-8 else observed_order(bulks, inverse=True)
    mesh_order = float("nan") if mesh_exact(mesh) else observed_order(mesh)
    return Benchmark(name, label, quantity, value, closed, bulks[-1][1], bulks, order, mesh, mesh_order)


#: the patch test's growth: uniform and not symmetric (so that F = AG is told from F = AGᵀ)
PATCH_GROWTH = ((1.3, 0.2, -0.1), (0.05, 1.1, 0.15), (0.1, -0.05, 0.9))


def _free() -> Benchmark:
    return _block_benchmark(
        "free-growth",
        "1.35",
        "largest absolute stress / µ, G = diag(1.3, 1.1, 0.9)",
        0.0,
        lambda bulk, cells: free_stress(np.diag([1.3, 1.1, 0.9]), 1.0, bulk, cells),
        absolute=True,
    )


def _patch() -> Benchmark:
    return _block_benchmark(
        "patch-growth",
        "1.35",
        "largest |F − G| inside, boundary u = (G − 1)X, G not symmetric",
        0.0,
        lambda bulk, cells: affine_growth(PATCH_GROWTH, 1.0, bulk, (max(cells[0], 3), 3, 3))[1],
        absolute=True,
    )


def _walls_neo() -> Benchmark:
    closed = float(chapter["1.19"].twin(t=0.5, mu=1.0))
    return _block_benchmark(
        "walls-neo-hookean",
        "1.19",
        "σ between walls, g = 1.5",
        closed,
        lambda bulk, cells: walls_stress(1.5, 1.0, bulk, cells),
    )


def _mooney_rivlin():  # a SymPy expression
    from ..theory.constitutive import mooney_rivlin

    return mooney_rivlin(0.4, 0.1)


def _walls_any() -> Benchmark:
    from .. import rod

    W = _mooney_rivlin()
    closed = float(rod.walls_stress(0.5, W))
    return _block_benchmark(
        "walls-mooney-rivlin",
        "1.19",
        "σ between walls, any W: C1 = 0.4, C2 = 0.1",
        closed,
        lambda bulk, cells: walls_energy(W, 1.5, bulk, cells),
    )


def _walls_hooke() -> Benchmark:
    # small strain: the additive FE model and (1.18) agree to first order in t, so the study is in t
    times = (1e-1, 1e-2, 1e-3, 1e-4)
    pairs = []
    value = closed = float("nan")
    for t in times:
        closed = float(chapter["1.18"].twin(t=t, E=3.0))
        value = walls_hooke(t, 3.0)
        pairs.append((t, abs(value / closed - 1)))
    reference = float(chapter["1.18"].twin(t=1e-3, E=3.0))
    mesh = [(size(cells), abs(walls_hooke(1e-3, 3.0, cells=cells) / reference - 1)) for cells in BLOCKS]
    return Benchmark(
        "walls-hooke",
        "1.18",
        "small strain σ, E = 3µ, t = 1e-4",
        value,
        closed,
        pairs[-1][1],
        tuple(pairs),
        observed_order([(1 / t, e) for t, e in pairs], inverse=True),
        tuple(mesh),
        float("nan") if mesh_exact(mesh) else observed_order(mesh),
        variable="t",
    )


def _homeostasis() -> Benchmark:
    closed = float(chapter["1.50a"].twin(**{"lambda": 1.0}, sigma_star=-0.3, mu=1.0))
    # the chapter's §1.2 law σ = µ(α² − 1/α) is felupe's neo-Hookean with µ_felupe = µ (W = µ/2 (I1 − 3))
    return _block_benchmark(
        "homeostasis",
        "1.50a",
        "g∞, t* = −0.3µ, λ = 1",
        closed,
        lambda bulk, cells: homeostasis(-0.3, 1.0, bulk, cells=cells),
    )


def _load_control() -> Benchmark:
    # the follower load fixes the elastic state, so K and h do not enter: the study is in the time step
    load, target, time = 0.5, 0.2, 1.0
    closed = float(chapter["1.50c"].twin(gamma_0=1.0, k=1.0, sigma=load, sigma_star=target, t=time))
    pairs = []
    value = float("nan")
    for steps in (2, 4, 8):
        value = load_control(load, target, 1.0, 1e6, time=time, steps=steps, cells=BLOCKS[-1])[0]
        pairs.append((time / steps, abs(value / closed - 1)))
    mesh = tuple(
        (
            size(cells),
            abs(load_control(load, target, 1.0, 1e4, time=time, steps=8, cells=cells)[0] / closed - 1),
        )
        for cells in BLOCKS
    )
    return Benchmark(
        "load-control",
        "1.50c",
        "L(T)/L(0), σ = 0.5µ, t* = 0.2µ, T = 1/(kµ), Heun",
        value,
        closed,
        pairs[-1][1],
        tuple(pairs),
        observed_order(pairs),
        mesh,
        float("nan") if mesh_exact(mesh) else observed_order(mesh),
        variable="Δt",
    )


def _ring_benchmark(
    name: str, label: str, quantity: str, measure: Callable[[RingSolution], tuple[float, float]], opened: bool
) -> Benchmark:
    """A tube benchmark: ``measure(solution)`` gives (FE value, closed form) on each mesh.

    Its verdict is on the limit h → 0, K → ∞ of the relative error: Richardson's extrapolation in h
    from the two finest meshes (the elements' second order, which the mesh study observes), and in
    1/K from K = 1e5 and 1e6 on one mesh (first order). The finest mesh alone leaves an error of
    6e-4 (σ_θθ) and 1e-3 (Φ), too close to a closed form 0.1 % off; the limit leaves below 1e-5.
    """

    def at(bulk: float, radial: int) -> tuple[float, float, float]:
        solution = ring(**TUBE, bulk=bulk, radial=radial, opened=opened)  # type: ignore[arg-type]
        return (solution.size, *measure(solution))

    mesh_pairs = []
    signed = []
    value = closed = float("nan")
    for radial in RADIAL:
        h, value, closed = at(1e6, radial)
        mesh_pairs.append((h, abs(value / closed - 1)))
        signed.append(value / closed - 1)
    # the K study on one mesh: the change of the FE value per decade of K (the h part cancels)
    bulks = (1e3, 1e4, 1e5)  # from 100 times the larger modulus
    values = [at(bulk, RADIAL[1])[1] for bulk in bulks]
    changes = tuple((bulks[i], abs(values[i] / values[i + 1] - 1)) for i in range(len(bulks) - 1))
    _, at_million, on_mesh = at(1e6, RADIAL[1])
    in_h = signed[-1] + (signed[-1] - signed[-2]) / 3.0  # e(h) = c h² + …: the limit h → 0
    in_k = -(values[-1] - at_million) / 9.0 / on_mesh  # e(K) = c/K + …: the rest left at K = 1e6
    limit = in_h + in_k
    return Benchmark(
        name,
        label,
        quantity + " (h → 0, K → ∞)",
        closed * (1.0 + limit),
        closed,
        abs(limit),
        changes,
        observed_order(changes, inverse=True),
        tuple(mesh_pairs),
        observed_order(mesh_pairs),
    )


def _tube_residual() -> Benchmark:
    from .. import tube

    closed = tube.bilayer(**TUBE)  # type: ignore[arg-type]

    def measure(solution: RingSolution) -> tuple[float, float]:
        # the innermost row of cells: its mean FE hoop stress against T.3 at its mean current radius
        row = solution.row == 0
        radius = float(np.mean(solution.radius[row]))
        return float(np.mean(solution.hoop[row])), float(closed.stress(radius)[1])

    return _ring_benchmark("tube-residual", "T.3", "σ_θθ at the inner cells, plane strain", measure, False)


def _tube_opening() -> Benchmark:
    from .. import tube

    angle = tube.bilayer(**TUBE).opening_angle()  # type: ignore[arg-type]
    return _ring_benchmark(
        "tube-opening",
        "T.7",
        "opening angle Φ = 2π(1 − κ)",
        lambda solution: (2 * math.pi * (1 - solution.kappa), angle),
        True,
    )


#: the FE benchmarks by name
BENCHMARKS: dict[str, Callable[[], Benchmark]] = {
    "free-growth": _free,
    "patch-growth": _patch,
    "walls-hooke": _walls_hooke,
    "walls-neo-hookean": _walls_neo,
    "walls-mooney-rivlin": _walls_any,
    "homeostasis": _homeostasis,
    "load-control": _load_control,
    "tube-residual": _tube_residual,
    "tube-opening": _tube_opening,
}


#: the largest error each benchmark accepts, from its convergence study (``benchmarks/fe-mesh``): about
#: ten times the error observed at the finest mesh and largest K, or 2t and 3Δt² where those rule
TOLERANCES: dict[str, float] = {
    "free-growth": 1e-8,  # absolute, rounding: about 1e-16 K/µ
    "patch-growth": 1e-12,  # absolute, rounding
    "walls-hooke": 2e-4,  # the model difference t = 1e-4 itself, first order
    "walls-neo-hookean": 1e-6,
    "walls-mooney-rivlin": 1e-6,
    "homeostasis": 1e-6,
    "load-control": 2e-4,  # Heun at 8 steps: 6.8e-5
    "tube-residual": 1e-4,  # the h → 0, K → ∞ limit: 7.6e-6 (32 cells across: 1.6e-4)
    "tube-opening": 1e-4,  # the h → 0, K → ∞ limit: 3e-7 (32 cells across: 2.8e-4)
}


def _cache_file():  # a Path
    from .. import _cache

    fem = felupe()
    try:
        import tensortrax

        versions = f"{fem.__version__}-{tensortrax.__version__}"
    except ImportError:  # pragma: no cover - tensortrax comes with the fe extra
        versions = fem.__version__
    return _cache.folder() / f"fe-{_cache.key()}-{versions}.json"


def run_benchmark(name: str) -> Benchmark:
    """Run one FE benchmark and compare it with the registry's closed form (1.18–1.50c, T.3, T.7).

    The outcome is kept (per process, and on disk in morphosym's cache, keyed by the source and the
    versions of the numerics and of felupe), since the document and its figures ask for it again.

    Parameters
    ----------
    name : str
        A key of :data:`BENCHMARKS`.

    Returns
    -------
    Benchmark
        With its tolerance from :data:`TOLERANCES` (``.passed``).
    """
    if not isinstance(name, str) or name not in BENCHMARKS:
        raise ValueError(f"unknown FE benchmark {name!r}; choose one of {', '.join(BENCHMARKS)}")
    return _run(name)


@cache
def _run(name: str) -> Benchmark:
    path = None
    stored: dict = {}
    try:
        path = _cache_file()
        stored = json.loads(path.read_text()) if path.exists() else {}
    except (OSError, ValueError):
        stored = {}
    if name in stored:
        return Benchmark.from_dict(stored[name])
    outcome = dataclasses.replace(BENCHMARKS[name](), tolerance=TOLERANCES[name])
    if path is not None:
        try:
            stored[name] = outcome.as_dict()
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(stored, sort_keys=True))
        except OSError:
            pass
    return outcome
