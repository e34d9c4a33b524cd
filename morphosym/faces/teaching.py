"""What the teaching notebooks in ``derivations/`` call: a record shown as Markdown with LaTeX, plots
of the closed forms against the independent numerics, parameter sliders, and answer checks for the
exercises. The notebooks import and display only; every formula lives in the registry.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from .._derivation import Derivation, chapter
from .._numeric import lambdified
from .style import MARKERS, styled
from .style import figure as house_figure

__all__ = [
    "MutantTable",
    "Shown",
    "plot_eshelby_sign",
    "plot_homeostasis",
    "plot_layered",
    "plot_material_point",
    "plot_printed_against_derived",
    "plot_taber",
    "plot_tip_growth",
    "plot_tube_hoop",
    "plot_uniaxial_laws",
    "show",
    "slider",
    "try_to_fool",
]


class Shown:
    """A record for a notebook: renders as Markdown with LaTeX (``_repr_markdown_``) and as text."""

    def __init__(self, derivation: Derivation, checks: bool = False) -> None:
        self.derivation = derivation
        self.checks = checks

    def _repr_markdown_(self) -> str:
        from .myst import to_markdown

        d = self.derivation
        verification = d.check() if self.checks and d.checks else None
        return to_markdown(d, d.verify_steps(), verification)

    def __repr__(self) -> str:
        from .text import to_text

        d = self.derivation
        return to_text(d, d.verify_steps(), d.check() if self.checks and d.checks else None)


def show(label: str, checks: bool = False) -> Shown:
    """Show record ``label`` step by step in a notebook.

    Parameters
    ----------
    label : str
        A registered label, e.g. ``"1.21a"``.
    checks : bool
        Also run the independent checks and list their errors.

    Returns
    -------
    Shown
        Renders as Markdown with LaTeX in Jupyter, as text elsewhere.
    """
    return Shown(chapter[label], checks=checks)


def slider(function: Callable[..., Any], **ranges: tuple[float, float, float]) -> Any:
    """An ipywidgets slider over ``function``'s keyword arguments, or None without ipywidgets (1.21a).

    Parameters
    ----------
    function : callable
        A plotting function of this module.
    **ranges : (low, high, step)
        A float slider per argument.

    Returns
    -------
    ipywidgets.interactive or None
    """
    try:
        import ipywidgets
    except ImportError:  # the static plot next to it still reads
        return None
    widgets = {
        name: ipywidgets.FloatSlider(value=(low + high) / 2, min=low, max=high, step=step)
        for name, (low, high, step) in ranges.items()
    }
    return ipywidgets.interactive(function, **widgets)


def _axes(title: str) -> Any:
    """A teaching plot: the house style at a screen's size, built without pyplot (shown once inline)."""
    figure, axes = house_figure(5.2, 3.0)
    axes.set_title(title)
    return figure, axes


@styled
def plot_tip_growth(a: float = 1.0, k: float = 1.0, L0: float = 0.3) -> Any:
    """Tip growth: the closed form (1.5c) against the Lagrangian simulation of its check (1.5c).

    Parameters
    ----------
    a, k, L0 : float
        Zone length, rate and initial length (all > 0).

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .. import rod

    figure, axes = _axes("Tip growth: exponential, then linear (1.5c)")
    times = np.linspace(0.0, 4.0 / k, 200)  # kT = 4
    axes.plot(times, rod.tip_length(times, L0, a, k), label="closed form (1.5c)")
    d = chapter["1.5c"]
    check = d.checks[0]  # the Lagrangian simulation of the moving growth zone (1.4)
    span = 4.0
    _, simulated = check.run(d, {"a": a, "k": k, "L0_over_a": L0 / a, "kT": span})
    axes.plot(np.linspace(0.0, span / k, 13), simulated, label="Lagrangian simulation of (1.4)", **MARKERS)
    axes.set_xlabel("$t$")
    axes.set_ylabel("$l(t)$")
    axes.axhline(a, color="grey", linestyle=":", label="$l = a$")
    axes.legend()
    return figure


@styled
def plot_homeostasis(sigma_star_over_mu: float = 1.0) -> Any:
    """α* against σ*/µ (1.21a), with the root found by SciPy ODE integration of (1.20) between walls (1.21a).

    Parameters
    ----------
    sigma_star_over_mu : float
        The marked value of σ*/µ.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .. import rod

    figure, axes = _axes("Homeostasis between walls: the equilibrium stretch $\\alpha^*$ (1.21a)")
    ratios = np.linspace(-5.0, 5.0, 201)
    axes.plot(ratios, rod.homeostatic_stretch(ratios, 1.0), label="closed form (1.21a)")
    marks = np.linspace(-4.5, 4.5, 7)
    d = chapter["1.21a"]
    numeric = [d.checks[0].run(d, {"sigma_star_over_mu": q, "mu": 1.0, "k": 1.0})[1] for q in marks]
    axes.plot(marks, numeric, label="SciPy ODE integration of (1.20), $t \\to \\infty$", **MARKERS)
    axes.axvline(sigma_star_over_mu, color="grey", linestyle=":", label="the marked $\\sigma^*/\\mu$")
    axes.set_xlabel(r"$\sigma^*/\mu$")
    axes.set_ylabel(r"$\alpha^*$")
    axes.legend()
    return figure


@styled
def plot_uniaxial_laws(stretch_max: float = 2.0) -> Any:
    """σ(α) of the four energies by (1.48) with free lateral faces (1.49a).

    Parameters
    ----------
    stretch_max : float
        The largest stretch shown (> 1).

    Returns
    -------
    matplotlib.figure.Figure
    """

    from ..symbols import alpha
    from ..theory.constitutive import ENERGIES, uniaxial_stress

    constants = {"neo-hookean": (1.0,), "mooney-rivlin": (0.3, 0.2), "gent": (1.0, 5.0), "fung": (1.0, 1.0)}
    figure, axes = _axes("Uniaxial tension from the strain energy, (1.48) with p eliminated")
    stretches = np.linspace(0.5, stretch_max, 200)
    for name, energy in ENERGIES.items():
        law = lambdified(alpha, uniaxial_stress(energy(*constants[name])), "numpy")
        axes.plot(stretches, law(stretches), label=f"{name}, constants {constants[name]}")
    axes.set_xlabel(r"stretch $\alpha$")
    axes.set_ylabel(r"stress $\sigma$")
    axes.legend()
    return figure


@styled
def plot_layered(d: float = 3.0, Lh: float = 2.5) -> Any:
    """The layered tumour of Fig 1.5: front l(t) and stress n(t), with the asymptote (1.32).

    Parameters
    ----------
    d, Lh : float
        Wall distance and healthy-layer length (units of a), d > Lh.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .. import tumour

    figure, axes = _axes(f"Layered tumour, $d = {d:g}\\,a$, $L_h = {Lh:g}\\,a$ (1.26) to (1.32)")
    try:
        solution = tumour.layered(d=d, Lh=Lh)
    except ValueError as error:  # a slider may reach a start outside Phase 1: say so on the plot
        axes.text(0.02, 0.5, str(error).replace("_", " "), transform=axes.transAxes, wrap=True, fontsize=7)
        return figure
    times = np.linspace(0.0, solution.t_end, 300)
    axes.plot(times, solution.l(times), label="front $l(t)/a$")
    axes.plot(times, solution.n(times), label=r"stress $n(t) = \sigma/|\sigma^*|$")
    axes.axhline(solution.l_inf, color="grey", linestyle=":", label="asymptote (1.32)")
    axes.set_xlabel(r"time $t\,\kappa u_0$")
    axes.legend()
    return figure


@styled
def plot_material_point(k: float = 1.0, target: float = -0.3) -> Any:
    """The Cauchy law (1.50) under displacement and under load: homeostasis or none (1.50a).

    Parameters
    ----------
    k : float
        Rate constant, > 0.
    target : float
        Homeostatic stress t* (µ = 1).

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..theory.growth import material_point

    figure, axes = _axes("A growing material point: displacement against load control (1.50a to c)")
    held = material_point("cauchy", "displacement", target=target, stretch=1.0, k=k, t_end=10.0)
    loaded = material_point("cauchy", "load", target=target, load=target + 0.1, k=k, t_end=10.0)
    axes.plot(held.times, held.growth, label=r"displacement control: $g \to \lambda/\alpha^*(t^*)$")
    axes.plot(loaded.times, loaded.growth, label="load control: $g$ grows without bound")
    axes.set_yscale("log")
    axes.set_xlabel("$t$")
    axes.set_ylabel("growth $g$")
    axes.legend()
    return figure


@styled
def plot_eshelby_sign(k_E: float = -1.0) -> Any:
    """The Eshelby law (1.51) under displacement control: attracting only for k_E < 0 (1.51d).

    Parameters
    ----------
    k_E : float
        Rate constant of (1.51), non-zero.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..theory.growth import material_point

    figure, axes = _axes(f"Eshelby law, displacement control, $k_E = {k_E:g}$ (1.51d)")
    run = material_point("eshelby", "displacement", target=-0.1, k=k_E, stretch=1.2, t_end=8.0)
    axes.plot(run.times, run.distance, label=r"$|E_{11} - e^*|$")
    axes.set_yscale("log")
    axes.set_xlabel("$t$")
    axes.legend()
    return figure


@styled
def plot_taber(target_rate: float = 1.0) -> Any:
    """Taber's law from two initial targets: different equilibria, as the chapter objects (1.50e).

    Parameters
    ----------
    target_rate : float
        Taber's b.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..theory.growth import material_point

    figure, axes = _axes(f"Taber's law, $b = {target_rate:g}$: the equilibrium remembers $t^*(0)$ (1.50e)")
    for initial in (0.3, 0.6):
        run = material_point(
            "taber", "displacement", target=initial, stretch=1.2, target_rate=target_rate, t_end=30.0
        )
        axes.plot(run.times, run.growth, label=f"$g(t)$, $t^*(0) = {initial}$")
    axes.set_xlabel("$t$")
    axes.legend()
    return figure


@styled
def plot_printed_against_derived(
    label: str = "1.18b", variable: str = "alpha", low: float = 0.5, high: float = 2.0
) -> Any:
    """A record's printed form against its derived result along one variable, the others at 1 (1.18b).

    Parameters
    ----------
    label : str
        A record with a printed form (an erratum shows the difference).
    variable : str
        The name of the symbol along the horizontal axis.
    low, high : float
        Its range, low < high.

    Returns
    -------
    matplotlib.figure.Figure
    """

    from ..notation import latex
    from ._typeset import printed_math

    d = chapter[label]
    if printed_math(d) is None:
        raise ValueError(f"label {label!r} has no printed form: choose a record the chapter prints")
    if not low < high:
        raise ValueError(f"low must be < high, got low={low!r}, high={high!r}")
    sides = [(d.result.rhs, "derived by morphosym"), (d.printed.rhs, "as printed in the chapter")]
    symbols = set().union(*(side.free_symbols for side, _ in sides))
    axis = [s for s in symbols if s.name == variable]
    if not axis:
        names = ", ".join(sorted(s.name for s in symbols))
        raise ValueError(f"variable {variable!r} is not in ({label}); choose one of {names}")
    rest = {s: 1.0 for s in symbols if s != axis[0]}
    figure, axes = _axes(f"({label}): the printed form against the derivation, other symbols = 1")
    where = np.linspace(low, high, 200)
    for (side, name), style in zip(sides, ("-", "--"), strict=True):
        values = lambdified(axis[0], side.subs(rest), "numpy")(where)
        axes.plot(where, np.broadcast_to(values, where.shape), style, label=name)
    axes.set_xlabel(f"${latex(axis[0])}$")
    axes.set_ylabel(f"${latex(d.result.lhs)}$")
    axes.legend()
    return figure


class MutantTable:
    """The mutants of one record and which stage caught each, as a Markdown table."""

    def __init__(self, rows: list[tuple[str, str, str, str]]) -> None:
        self.rows = rows

    def _repr_markdown_(self) -> str:
        lines = ["| mutation | mutated result or derivation | outcome | caught by |", "|---|---|---|---|"]
        for operator, result, status, by in self.rows:
            shown = result if operator.startswith("planted:") else f"${result}$"  # a planting: prose
            lines.append(f"| {operator} | {shown} | {status} | {by.replace('|', '/')} |")
        return "\n".join(lines)

    def __repr__(self) -> str:
        return "\n".join(f"{o}: {s} ({b})" for o, _, s, b in self.rows)


def try_to_fool(label: str) -> MutantTable:
    """Mutate a record's result (flip a sign, scale a side, swap symbols) and fake its derivation.

    Parameters
    ----------
    label : str
        A registered label, e.g. ``"1.18b"``.

    Returns
    -------
    MutantTable
        One row per mutant: ``killed`` when a stage catches it (the conclusion: the last step no
        longer states it; an independent check; the comparison with the chapter's print), with the
        stages that did; ``survived`` when none does; ``equivalent`` when the mutant is the same
        relation in disguise. Then one row per planted derivation (an unrelated identity for a
        step, the steps cut, one premise stating the result, a lying last step, a constant
        deep in the result): ``killed`` when the steps or the conclusion catch it, with the stage.

    Raises
    ------
    KeyError
        ``label`` is not a registered label (the message names the nearest ones).
    """
    from .._mutation import judge, mutants
    from ..notation import latex

    d = chapter[label]
    rows = []
    for mutant in mutants(d):
        outcome = judge(d, mutant)
        if outcome.status == "equivalent":
            rows.append((mutant.operator, latex(mutant.result), "equivalent", outcome.by))
            continue
        stages = outcome.stages
        by = "; ".join(f"checks ({outcome.by})" if stage == "checks" else stage for stage in stages)
        rows.append((mutant.operator, latex(mutant.result), "killed" if stages else "survived", by or "—"))
    from .._planted import judge as judge_planted
    from .._planted import plantings

    for planting in plantings(d):  # the derivation faked: its steps or its conclusion must notice
        planted = judge_planted(d, planting)
        status = {"caught": "killed"}.get(planted.status, planted.status)
        by = "; ".join(planted.stages) + (f" ({planted.why})" if planted.status == "caught" else "")
        if planted.status == "equivalent":
            by = planted.why
        rows.append((f"planted: {planting.operator}", planting.where, status, by or "—"))
    return MutantTable(rows)


@styled
def plot_tube_hoop(inner_hoop: float = 1.2) -> Any:
    """The residual hoop stress of a bilayer tube whose inner layer grows in the hoop direction (T.3).

    Parameters
    ----------
    inner_hoop : float
        The inner layer's γ_θ (> 0); everything else 1, A = 1, H = 1.5, B = 2, plane strain.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..tube import bilayer
    from ..tube.layers import integrate_layer

    figure, axes = _axes(f"Residual hoop stress, inner layer's hoop growth {inner_hoop:g} (T.3)")
    inner = (1.0, float(inner_hoop), 1.0)
    t = bilayer(1.0, 1.5, 2.0, inner, (1.0, 1.0, 1.0))
    for low, high in ((t.a, t.h), (t.h * (1 + 1e-12), t.b)):
        where = np.linspace(low, high, 100)
        axes.plot(
            where, t.stress(where)[1], "-", color="C0", label="closed form (T.3)" if low == t.a else None
        )
    common = {"lambda": 1.0, "kappa": 1.0, "mu": 1.0, "gamma_r": 1.0, "gamma_z": 1.0}
    left = integrate_layer(
        common | {"R0": 1.0, "r0": t.a, "gamma_theta": inner[1]}, np.linspace(1.0, 1.5, 6), 0.0
    )
    right = integrate_layer(
        common | {"R0": 1.5, "r0": left["r"][-1], "gamma_theta": 1.0},
        np.linspace(1.5, 2.0, 6),
        left["sigma_rr"][-1],
    )
    axes.plot(
        np.hstack([left["r"], right["r"]]),
        np.hstack([left["sigma_tt"], right["sigma_tt"]]),
        label="shooting the radial BVP",
        color="C1",
        **MARKERS,
    )
    axes.axhline(0.0, color="0.5", lw=0.6)
    axes.set_xlabel("current radius $r$")
    axes.set_ylabel(r"$\sigma_{\theta\theta}/\mu$")
    axes.legend()
    return figure
