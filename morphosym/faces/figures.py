"""The chapter's figures, redrawn from the registry's closed forms with their independent numerics.

``FIGURES`` maps a label to a function drawing it: ``"1.3"`` (the nutrient in spheres of three
sizes), ``"1.5"`` (stress and front of the layered tumour) and ``"front-1d"`` (the 1D front across
the phase switch). Each is written as PNG and PDF with fixed metadata, so that the same input gives
the same bytes.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from .. import tumour
from .._derivation import chapter
from ..tumour import _nutrient
from .style import COLUMN, DOUBLE, MARKERS, PALETTE, house_style, styled
from .style import figure as house_figure

# fixed metadata: no dates, no version strings, so that the files are reproducible byte for byte
_PNG_METADATA = {"Software": None}
_PDF_METADATA = {"Creator": None, "Producer": None, "CreationDate": None}


@styled
def figure_1_3() -> Any:
    """Fig 1.3: u(r)/U_b against r/b_cr for b < b_cr, b = b_cr and b > b_cr (1.16a, 1.16c, 1.16d)."""
    from matplotlib.patches import Patch

    D_, Q_, Ub_ = 1.0, 1.0, 1.0
    critical = float(tumour.sphere_critical_radius(D_, Q_, Ub_))
    figure, panels = house_figure(DOUBLE, 2.3, 1, 3)
    cases = (
        (0.6, r"(i) $b = 0.6\,b_{\mathrm{cr}}$"),
        (1.0, r"(ii) $b = b_{\mathrm{cr}}$"),
        (2.0, r"(iii) $b = 2\,b_{\mathrm{cr}}$"),
    )
    for axes, colour, (factor, name) in zip(panels, PALETTE[:3], cases, strict=True):
        radius = factor * critical
        where = np.linspace(0.0, radius, 201)
        if factor <= 1.0:
            closed = chapter["1.16a"].twin(r=where, b=radius, D=D_, Q=Q_, U_b=Ub_)
            numeric = tumour.sphere._bvp_sphere(radius, D_, Q_, Ub_, necrotic=False)
        else:
            core = float(tumour.sphere_necrotic_radius(radius, D_, Q_, Ub_))
            rim = where >= core
            closed = np.zeros_like(where)
            closed[rim] = chapter["1.16c"].twin(r=where[rim], rho=core, D=D_, Q=Q_)
            numeric = tumour.sphere._bvp_sphere(radius, D_, Q_, Ub_, necrotic=True)
            axes.axvspan(0.0, core / critical, color="0.88", zorder=0, lw=0)
        axes.plot(where / critical, closed / Ub_, "-", color=colour)
        marks = np.linspace(0.0, radius, 11)
        axes.plot(marks / critical, numeric(marks) / Ub_, color=colour, **MARKERS)
        axes.set_title(name)
        axes.set_xlim(0.0, factor * 1.02)
        axes.set_ylim(-0.02, 1.05)
        axes.set_xlabel(r"$r/b_{\mathrm{cr}}$")
    panels[0].set_ylabel(r"nutrient $u/U_b$")
    handles = [
        panels[0].plot([], [], "-", color="0.2", label="closed form (1.16a, c, d)")[0],
        panels[0].plot([], [], color="0.2", label="BVP collocation (SciPy)", **MARKERS)[0],
        Patch(color="0.88", label="necrotic core, $u = 0$"),
    ]
    panels[0].legend(handles=handles, loc="lower left")
    figure.suptitle(
        r"Fig 1.3: nutrient in spheres of three sizes, $b_{\mathrm{cr}} = \sqrt{6 D U_b / Q}$", fontsize=9
    )
    return figure


@styled
def figure_1_5() -> Any:
    """Fig 1.5: n(t) and l(t) of the layered tumour, neo-Hookean µ_i = −σ* (1.26)–(1.32)."""
    solution = tumour.layered()
    times = np.linspace(0.0, solution.t_end, 401)
    marks = np.linspace(0.0, solution.t_end, 11)
    stress_marks, front_marks = tumour._walls_model._dimensional_model(
        {**tumour._walls_model._DIMENSIONAL, "d": solution.d, "Lh": solution.Lh, "L0": solution.L0}, marks
    )
    figure, (left, right) = house_figure(DOUBLE, 2.6, 1, 2)
    left.plot(times, solution.n(times), "-", label="closed-form phases (1.26) to (1.31)")
    left.plot(marks, stress_marks, color=PALETTE[0], label="dimensional model, rescaled", **MARKERS)
    left.axhline(-1.0, color="0.4", ls="--", lw=0.8, label=r"$n = -1$, that is $\sigma = \sigma^*$")
    left.set_xlabel(r"time $t\,\kappa u_0$")
    left.set_ylabel(r"stress $n = \sigma/|\sigma^*|$")
    right.plot(times, solution.l(times), "-", label="closed-form phases (1.26) to (1.31)")
    right.plot(marks, front_marks, color=PALETTE[0], label="dimensional model, rescaled", **MARKERS)
    right.axhline(
        solution.l_inf, color="0.4", ls="--", lw=0.8, label=rf"(1.32): $l \to {solution.l_inf:.4f}\,a$"
    )
    right.axhline(1.0, color="0.6", ls="-.", lw=0.8, label=r"$l = a$, the permeation length")
    right.set_xlabel(r"time $t\,\kappa u_0$")
    right.set_ylabel(r"front $l/a$")
    for axes in (left, right):
        if math.isfinite(solution.t_switch):
            axes.axvline(solution.t_switch, color="0.6", ls=":", lw=0.9, label=r"end of Phase 1 ($l = a$)")
        axes.legend(loc="best")
    figure.suptitle(
        rf"Fig 1.5: $d = {solution.d:g}\,a$, $L_h = {solution.Lh:g}\,a$, $L_0 = {solution.L0:g}\,a$, "
        r"$\mu_i = -\sigma^*$",
        fontsize=9,
    )
    return figure


@styled
def figure_front_1d() -> Any:
    """The 1D front l(t)/a: closed form (1.14b), quasi-static numerics and the full problem (1.8)."""
    start = 0.2
    switch = float(tumour.crossover_time(start, 1.0, 1.0))
    times = np.linspace(0.0, switch + 4.0, 401)
    marks = np.linspace(0.0, switch + 4.0, 13)
    _, numeric = tumour.one_d._front_simulation(
        {"a": 1.0, "kappa": 1.0, "u0": 1.0, "l0_over_a": start}, t_end=float(marks[-1])
    )
    full = _nutrient.full_problem(start, 0.03, float(marks[-1]), marks, cells=80)
    figure, axes = house_figure(COLUMN, 2.6)
    axes.plot(times, tumour.front_1d(times, start, 1.0, 1.0), "-", label="closed form (1.11a), (1.14)")
    axes.plot(
        marks, numeric(marks), color=PALETTE[0], label="quasi-static: BVP and event at $l = a$", **MARKERS
    )
    axes.plot(
        marks, full.front, "x", color=PALETTE[1], ms=4, label=r"full problem (1.8), $\kappa u_0 a^2/D = 0.03$"
    )
    axes.plot(times, start * np.exp(times), ":", color="0.4", label=r"$l_0 e^{\kappa u_0 t}$ (1.11b)")
    axes.axvline(
        switch,
        color="0.6",
        ls="--",
        lw=0.8,
        label=rf"$t_{{\mathrm{{cr}}}} = {switch:.3f}/(\kappa u_0)$ (1.14a)",
    )
    axes.set_ylim(0.0, float(tumour.front_1d(times[-1], start, 1.0, 1.0)) * 1.1)
    axes.set_xlabel(r"time $t\,\kappa u_0$")
    axes.set_ylabel(r"front $l/a$")
    axes.set_title(rf"The 1D tumour front from $l_0 = {start:g}\,a$")
    axes.legend(loc="upper left")
    return figure


#: the bilayer tube of the tube figures: reference radii, moduli
_TUBE = (1.0, 1.5, 2.0)


@styled
def figure_tube_hoop() -> Any:
    """The residual hoop stress across the wall of a grown bilayer tube, closed form and BVP (T.3)."""
    from ..tube import bilayer
    from ..tube.layers import integrate_layer

    figure, axes = house_figure(COLUMN, 2.6)
    cases = (
        ((1.0, 1.2, 1.0), (1.0, 1.0, 1.0), r"inner layer grows, $\gamma_\theta = 1.2$"),
        ((1.0, 1.0, 1.0), (1.0, 1.2, 1.0), r"outer layer grows, $\gamma_\theta = 1.2$"),
    )
    for colour, (inner, outer, name) in zip(PALETTE[:2], cases, strict=True):
        t = bilayer(*_TUBE, inner, outer)
        for low, high in ((t.a, t.h), (t.h * (1 + 1e-12), t.b)):
            where = np.linspace(low, high, 100)
            axes.plot(where, t.stress(where)[1], "-", color=colour, label=name if low == t.a else None)
        common = {"lambda": 1.0, "kappa": 1.0, "mu": 1.0}
        first = {"R0": _TUBE[0], "r0": t.a, "gamma_r": inner[0], "gamma_theta": inner[1], "gamma_z": inner[2]}
        left = integrate_layer(first | common, np.linspace(_TUBE[0], _TUBE[1], 6), 0.0)
        second = {"R0": _TUBE[1], "r0": left["r"][-1], "gamma_r": outer[0], "gamma_theta": outer[1]}
        right = integrate_layer(
            second | {"gamma_z": outer[2]} | common, np.linspace(_TUBE[1], _TUBE[2], 6), left["sigma_rr"][-1]
        )
        for fields in (left, right):
            axes.plot(fields["r"], fields["sigma_tt"], color=colour, **MARKERS)
    axes.plot([], [], color="0.3", label="shooting the radial BVP (SciPy)", **MARKERS)
    axes.axhline(0.0, color="0.5", lw=0.6)
    axes.set_xlabel(r"current radius $r$ ($A = 1$, $H = 1.5$, $B = 2$)")
    axes.set_ylabel(r"hoop stress $\sigma_{\theta\theta}/\mu$")
    axes.set_title("Residual hoop stress of a grown bilayer tube (T.3)")
    axes.legend(loc="center right")
    return figure


@styled
def figure_tube_opening() -> Any:
    """The opening angle of the cut ring against the growth mismatch, closed form and energy (T.6, T.7)."""
    from ..tube import _energy, bilayer

    figure, axes = house_figure(COLUMN, 2.6)
    mismatch = np.linspace(0.8, 1.25, 31)
    for colour, which, name in (
        (PALETTE[0], "inner", "inner layer's"),
        (PALETTE[1], "outer", "outer layer's"),
    ):
        angles = []
        for g in mismatch:
            growth = (1.0, float(g), 1.0)
            inner, outer = (growth, (1.0, 1.0, 1.0)) if which == "inner" else ((1.0, 1.0, 1.0), growth)
            angles.append(bilayer(*_TUBE, inner, outer).opening_angle())
        axes.plot(mismatch, np.degrees(angles), "-", color=colour, label=f"{name} hoop growth: closed form")
        marks = mismatch[::6]
        energy = []
        for g in marks:
            growth = (1.0, float(g), 1.0)
            layers = (growth, (1.0, 1.0, 1.0)) if which == "inner" else ((1.0, 1.0, 1.0), growth)
            energy.append(_energy.opening_angle(_TUBE, layers, (1.0, 1.0)))
        axes.plot(marks, np.degrees(energy), color=colour, **MARKERS)
    axes.plot([], [], color="0.3", label="energy minimisation", **MARKERS)
    axes.axhline(0.0, color="0.5", lw=0.6)
    axes.set_xlabel(r"hoop growth $\gamma_\theta$ of one layer (the other: 1)")
    axes.set_ylabel(r"opening angle $\Phi$ (degrees)")
    axes.set_title(r"The opening angle $\Phi = 2\pi(1 - \kappa)$ (T.6, T.7)")
    axes.legend(loc="upper left")
    return figure


@styled
def figure_tube_buckling() -> Any:
    """The growth-free tube's critical strain against its slenderness, with Euler's limit (T.8)."""
    from ..tube.buckling import collocation_buckling, euler_buckling, euler_strain

    figure, axes = house_figure(COLUMN, 2.6)
    slenderness = np.geomspace(5.0, 100.0, 12)
    for colour, inner in zip(PALETTE[:2], (0.5, 0.9), strict=True):
        exact = np.array([1 - euler_buckling(inner, 1.0, s) for s in slenderness])
        euler = np.array([euler_strain(inner, 1.0, s) for s in slenderness])
        axes.loglog(
            slenderness, np.abs(exact / euler - 1), "-", color=colour, label=f"$A/B = {inner:g}$: shooting"
        )
        colloc = np.array([1 - collocation_buckling(inner, 1.0, s) for s in slenderness[::3]])
        axes.loglog(slenderness[::3], np.abs(colloc / euler[::3] - 1), color=colour, **MARKERS)
    axes.loglog(slenderness, 4 / slenderness**2, ":", color="0.4", label=r"slope $-2$: $(B/L)^2$")
    axes.plot([], [], color="0.3", label="Chebyshev collocation", **MARKERS)
    axes.set_xlabel(r"slenderness $L/B$")
    axes.set_ylabel(r"$|\varepsilon_{\mathrm{cr}}/\varepsilon_{\mathrm{Euler}} - 1|$")
    axes.set_title("Buckling of the tube: the 3D problem against Euler (T.8)")
    axes.legend(loc="lower left")
    return figure


@styled
def figure_tube_growth_buckling() -> Any:
    """How growth alters buckling: the grown tube's critical strain against Euler's for its shape (T.8)."""
    from ..tube import bilayer
    from ..tube.buckling import euler_strain, grown_buckling

    figure, axes = house_figure(COLUMN, 2.6)
    radii, length = (0.5, 0.75, 1.0), 20.0
    mismatch = np.linspace(0.85, 1.15, 7)
    for colour, which, name in ((PALETTE[0], "inner", "inner"), (PALETTE[1], "outer", "outer")):
        for method, style in (("shooting", "-"), ("collocation", "markers")):
            marks = mismatch if method == "shooting" else mismatch[::3]
            ratios = []
            for g in marks:
                growth = (1.0, float(g), 1.0)
                inner, outer = (growth, (1.0, 1.0, 1.0)) if which == "inner" else ((1.0, 1.0, 1.0), growth)
                free = bilayer(*radii, inner, outer, axial="free")
                result = grown_buckling(*radii, inner, outer, length, method=method)
                shape = euler_strain(free.a, free.b, free.axial_stretch * length)
                ratios.append(result.strain / shape)
            if style == "-":
                axes.plot(marks, ratios, "-", color=colour, label=f"hoop growth of the {name} layer")
            else:
                axes.plot(marks, ratios, color=colour, **MARKERS)
    axes.plot([], [], color="0.3", label="Chebyshev collocation (lines: shooting)", **MARKERS)
    axes.axhline(1.0, color="0.5", lw=0.6)
    axes.set_xlabel(r"hoop growth $\gamma_\theta$ of one layer (the other: 1)")
    axes.set_ylabel(r"$\varepsilon_{\mathrm{cr}}\,/\,\varepsilon_{\mathrm{Euler}}$ of the grown shape")
    axes.set_title(r"Growth alters buckling: $A = 0.5$, $H = 0.75$, $B = 1$, $L = 20$")
    axes.legend(loc="best")
    return figure


@styled
def figure_fe_convergence() -> Any:
    """The FE benchmarks' error against the bulk modulus on felupe (1.19, 1.50a)."""
    from .. import fe

    figure, axes = house_figure(COLUMN, 2.6)
    for colour, name in zip(
        PALETTE[:3], ("walls-neo-hookean", "walls-mooney-rivlin", "homeostasis"), strict=True
    ):
        b = fe.run_benchmark(name)
        bulks = np.array([k for k, _ in b.study])
        errors = np.array([e for _, e in b.study])
        axes.loglog(bulks, errors, "-", color=colour, label=f"{b.name} ({b.label})")
        axes.loglog(bulks, errors, color=colour, **MARKERS)
    bulks = np.array([1e3, 1e6])
    axes.loglog(bulks, 0.05 / bulks, ":", color="0.4", label=r"slope $-1$")
    axes.set_xlabel(r"bulk modulus $K/\mu$")
    axes.set_ylabel("relative FE error")
    axes.set_title("felupe against the closed forms")
    axes.legend(loc="upper right")
    return figure


@styled
def figure_fe_mesh() -> Any:
    """The grown tube's FE error against the element size on felupe: second order in h (T.3, T.7)."""
    from .. import fe

    figure, axes = house_figure(COLUMN, 2.6)
    for colour, name in zip(PALETTE[:2], ("tube-residual", "tube-opening"), strict=True):
        b = fe.run_benchmark(name)
        sizes = np.array([h for h, _ in b.mesh])
        errors = np.array([e for _, e in b.mesh])
        axes.loglog(sizes, errors, "-", color=colour, label=f"{b.name} ({b.label})")
        axes.loglog(sizes, errors, color=colour, **MARKERS)
        start = b.mesh[0]
    sizes = np.array([start[0], start[0] / 4])
    axes.loglog(sizes, 2 * start[1] * (sizes / sizes[0]) ** 2, ":", color="0.4", label=r"slope $2$")
    axes.set_xlabel(r"element size $h/B$")
    axes.set_ylabel("relative FE error")
    axes.set_title(r"The grown tube on felupe, $K = 10^6\mu$")
    axes.legend(loc="lower right")
    return figure


#: the figures that need felupe (the FE benchmarks)
FE_FIGURES = ("fe-convergence", "fe-mesh", "tube-folded")


@styled
def figure_tube_folding() -> Any:
    """Mucosal folding: the critical growth g_cr(n) of each mode, three mucosa thicknesses (§1.4.4)."""
    from ..tube import folding

    figure, axes = house_figure(COLUMN, 2.6)
    modes = range(2, 19)
    for colour, inner in zip(PALETTE[:3], (1.1, 1.2, 1.4), strict=True):
        tube = folding(1.0, inner, 2.0, outer_face="fixed", modes=modes)
        curve = tube.curve()
        axes.plot(list(curve), list(curve.values()), "-", color=colour, label=f"$H = {inner:g}$")
        axes.plot([tube.mode], [tube.growth], "v", color=colour, ms=5)
        check = folding(1.0, inner, 2.0, outer_face="fixed", method="compound")
        marks = [2, 10, 18]
        axes.plot(marks, [check.critical(n) for n in marks], color=colour, **MARKERS)
    axes.plot([], [], color="0.3", label="compound matrix (lines: collocation)", **MARKERS)
    axes.plot([], [], "v", color="0.3", ms=5, label=r"the pattern $n_{\mathrm{cr}}$")
    axes.set_xlabel(r"number of folds $n$")
    axes.set_ylabel(r"critical growth $g_{\mathrm{cr}}(n)$")
    axes.set_title(r"Mucosal folding: $A = 1$, $B = 2$ held, $\mu_i = \mu_o$, isotropic growth")
    axes.legend(loc="upper right")
    return figure


#: the phase diagram's mucosa thicknesses (H − A)/A and modulus ratios µ_i/µ_o (A = 1, B = 2)
_PHASE_THICKNESS = (0.06, 0.12, 0.25, 0.5)
_PHASE_RATIOS = (0.25, 1.0, 4.0)
_PHASE_FOLDS = (4, 6, 10, 20, 40, 60, 100)


def _phase_pattern(h: float, ratio: float, face: str, start: int) -> int | None:
    """n_cr of the mucosa (h, µ_i/µ_o) by descent from ``start``, or None where no mode folds for g <= 8."""
    from ..tube import folding

    tube = folding(1.0, 1.0 + h, 2.0, mu_inner=ratio, mu_outer=1.0, outer_face=face, modes=range(2, 201))
    try:
        return tube.descend(start)
    except ValueError:  # the tube grows without folding (a thick mucosa with a free outer face)
        return None


@styled
def figure_tube_folding_phases() -> Any:
    """n_cr against the mucosa's thickness and modulus ratio, free and fixed outer face (§1.4.4)."""
    figure, panels = house_figure(DOUBLE, 2.5, 1, 2)
    line = {**MARKERS, "linestyle": "-", "fillstyle": "full"}
    for axes, face in zip(panels, ("free", "fixed"), strict=True):
        for colour, ratio in zip(PALETTE[:3], _PHASE_RATIOS, strict=True):
            points: list[tuple[float, int]] = []
            # the first start from the film's wavelength, A/(h (µ_i/3µ_o)^(1/3)); then n ~ 1/h
            start = round(1.0 / (_PHASE_THICKNESS[0] * (ratio / 3.0) ** (1.0 / 3.0)))
            for h in _PHASE_THICKNESS:
                if points:
                    start = round(points[-1][1] * points[-1][0] / h)
                n = _phase_pattern(h, ratio, face, max(2, min(200, start)))
                if n is None:
                    break  # a thicker mucosa folds even less
                points.append((h, n))
            if points:
                xs, ys = zip(*points, strict=True)
                axes.plot(xs, ys, color=colour, label=rf"$\mu_i/\mu_o = {ratio:g}$", **line)
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.set_xticks(_PHASE_THICKNESS, [f"{h:g}" for h in _PHASE_THICKNESS])
        axes.set_xticks([], minor=True)
        axes.set_yticks(_PHASE_FOLDS, [str(n) for n in _PHASE_FOLDS])
        axes.set_yticks([], minor=True)
        axes.set_ylim(3, 200)
        axes.set_xlabel(r"mucosa thickness $(H - A)/A$")
        axes.set_title(f"outer face {face}")
    panels[0].text(
        0.97,
        0.97,
        "a line ends where the mucosa\nno longer folds for $g \\leq 8$",
        transform=panels[0].transAxes,
        ha="right",
        va="top",
        fontsize=7,
    )
    panels[0].set_ylabel(r"folds $n_{\mathrm{cr}}$")
    panels[1].legend(loc="upper right")
    return figure


#: the folded tube's geometry: a thin stiff mucosa inside a soft outer layer held at its radius
FOLDED = {"A": 1.0, "H": 1.06, "B": 2.0, "mu_inner": 10.0, "mu_outer": 1.0}


@styled
def figure_tube_folded() -> Any:
    """The folded mucosa on felupe, grown past g_cr: deformed ring coloured by hoop stress (§1.4.4)."""
    from matplotlib.collections import PolyCollection

    from ..fe import folded_ring

    ring = folded_ring(**FOLDED)
    figure, (left, right) = house_figure(DOUBLE, 3.0, 1, 2)
    current = ring.points + ring.displacement
    quads = current[ring.cells]
    polygons, values = [], []
    for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):  # the quarter mirrored in its symmetry lines
        polygons.extend(quads * np.array([sx, sy]))
        values.extend(ring.hoop_stress)
    limit = float(np.max(np.abs(ring.hoop_stress)))
    collection = PolyCollection(
        polygons, array=np.asarray(values), cmap="RdBu_r", edgecolors="face", linewidths=0.1
    )
    collection.set_clim(-limit, limit)
    left.add_collection(collection)
    left.set_aspect("equal")
    left.set_xlim(-2.1, 2.1)
    left.set_ylim(-2.1, 2.1)
    left.set_axis_off()
    bar = figure.colorbar(collection, ax=left, shrink=0.8)
    bar.set_label(r"hoop stress $\sigma_{\theta\theta}/\mu_o$")
    last = ring.growths[-1] / ring.critical
    left.set_title(rf"$g = {last:.2f}\,g_{{\mathrm{{cr}}}}$: {ring.mode} folds")
    ratio = np.asarray(ring.growths) / ring.critical
    right.semilogy(ratio, ring.amplitudes, "-", color=PALETTE[0], label="felupe, imperfection 1 per cent")
    right.semilogy(ratio, ring.amplitudes, color=PALETTE[0], **MARKERS)
    right.axvline(1.0, color="0.4", lw=0.8, ls=":", label=r"$g_{\mathrm{cr}}$ of the closed analysis")
    right.set_xlabel(r"growth $g\,/\,g_{\mathrm{cr}}$")
    right.set_ylabel(r"fold amplitude $/\,(H - A)$")
    right.set_title(r"$A = 1$, $H = 1.06$, $B = 2$ held, $\mu_i = 10\,\mu_o$")
    right.legend(loc="lower right")
    return figure


FIGURES: dict[str, Callable[[], Any]] = {
    "1.3": figure_1_3,
    "1.5": figure_1_5,
    "front-1d": figure_front_1d,
    "tube-hoop": figure_tube_hoop,
    "tube-opening": figure_tube_opening,
    "tube-buckling": figure_tube_buckling,
    "tube-growth-buckling": figure_tube_growth_buckling,
    "tube-folding": figure_tube_folding,
    "tube-folding-phases": figure_tube_folding_phases,
    "tube-folded": figure_tube_folded,
    "fe-convergence": figure_fe_convergence,
    "fe-mesh": figure_fe_mesh,
}


def _stored(label: str) -> Path:
    """The cache folder of the drawn figures: keyed by morphosym's source and the versions of the
    numerics (:func:`morphosym._cache.key`), of matplotlib and, for the FE figures, of felupe."""
    import zlib

    import matplotlib

    from .. import _cache

    versions = [matplotlib.__version__]
    if label in FE_FIGURES:
        try:
            import felupe
            import tensortrax

            versions += [felupe.__version__, tensortrax.__version__]
        except ImportError:  # pragma: no cover - drawn only where felupe is
            pass
    tag = zlib.crc32(repr(versions).encode())
    return _cache.folder() / f"figures-{_cache.key()}-{tag:08x}"


def write_figure(label: str, out: str | Path = ".", cached: bool = True) -> list[Path]:
    """Draw figure ``label`` (a key of :data:`FIGURES`) as PNG and PDF into ``out`` (Fig 1.3, Fig 1.5).

    A figure is computed from the registry's numerics, which take minutes for some (the tumour's
    simulations, the tube's solvers): the drawn files are kept in morphosym's cache, keyed by its
    source and the versions of what draws them, and copied from there while neither changes (the
    same bytes: the drawing is deterministic, and a test draws figures afresh against the build's).

    Parameters
    ----------
    label : str
        A key of :data:`FIGURES`: ``"1.3"``, ``"1.5"``, ``"front-1d"``, the tube's and the FE figures.
    out : str or Path
        Directory, created if missing.
    cached : bool
        Take the files from the cache where they are (default); ``False`` draws them again.

    Returns
    -------
    list of Path
        The two files written, ``fig-LABEL.png`` and ``fig-LABEL.pdf``.
    """
    if label not in FIGURES:
        raise ValueError(f"unknown figure {label!r}; choose one of {', '.join(FIGURES)}")
    directory = Path(out)
    directory.mkdir(parents=True, exist_ok=True)
    paths = [directory / f"fig-{label}.png", directory / f"fig-{label}.pdf"]
    store = _stored(label)
    kept = [store / path.name for path in paths]
    if cached and all(path.is_file() for path in kept):
        for source, target in zip(kept, paths, strict=True):
            target.write_bytes(source.read_bytes())
        return paths
    figure = FIGURES[label]()
    with house_style():
        figure.savefig(paths[0], metadata=_PNG_METADATA)
        figure.savefig(paths[1], metadata=_PDF_METADATA)
    try:  # a cache folder that cannot be written is simply not used
        store.mkdir(parents=True, exist_ok=True)
        for source, target in zip(paths, kept, strict=True):
            partial = target.with_name(f".{target.name}.{os.getpid()}")
            partial.write_bytes(source.read_bytes())
            os.replace(partial, target)  # whole files only: another process may read it now
    except OSError:
        pass
    return paths
