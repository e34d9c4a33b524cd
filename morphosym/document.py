"""The derivations document and ``morphosym build``: the registry as a paper (LaTeX, PDF), with the
figures, the errata (Markdown and JSON) and the verification record (JSON).

Everything is generated from the registry, so a new result appears without extra work. The output
is deterministic: no dates, records in chapter order, floats formatted with a fixed number of
digits; the PDF is compiled with ``SOURCE_DATE_EPOCH`` fixed.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import sympy as sp

from . import __version__, _typeset
from ._checks import Verification
from ._derivation import Derivation, StepCheck, chapter
from ._printing import latex, pretty
from ._prose import prose_latex

__all__ = ["BuildResult", "build", "derivations_tex", "errata_records", "verification_record"]

#: chapter sections, in order, with their headings (a record's section selects one)
SECTIONS: dict[str, str] = {
    "1.2": "Growing rods",
    "1.2.1": "Elastic rods",
    "1.2.2": "Pure growth and tip growth",
    "1.2.3": "Tumour growth driven by nutrient diffusion",
    "1.2.4": "Rods between walls and homeostasis",
    "1.2.5": "A tumour between walls: growth coupled to stress",
    "1.3": "The three-dimensional theory",
    "1.3.1": "Kinematics: F = AG",
    "1.3.2": "Mass and the balance laws",
    "1.3.3": "Constitutive laws",
    "1.3.4": "Growth laws",
    "1.3.5": "Thermodynamic restrictions of growth laws",
    "1.4": "The growing cylindrical tube (morphosym's addition: the chapter's conclusion names it, "
    "its text lacks it)",
    "1.4.1": "Residual stress in a grown bilayer",
    "1.4.2": "The opening-angle experiment",
    "1.4.3": "Stability: Euler buckling of the tube",
}

#: a figure drawn after the record that completes it
FIGURE_AFTER: dict[str, Any] = {
    "1.14b": (
        "front-1d",
        "The 1D tumour front across the phase switch: closed forms (lines), independent numerics",
    ),
    "1.16d": (
        "1.3",
        "Fig 1.3: the nutrient in spheres smaller than, equal to and larger than the critical radius",
    ),
    "1.32": ("1.5", "Fig 1.5: stress and size of the layered tumour between walls"),
    "T.3": ("tube-hoop", "The residual hoop stress across the wall of two grown bilayer tubes"),
    "T.7": ("tube-opening", "The opening angle of the cut ring against the hoop growth of one layer"),
    "T.8": (
        (
            "tube-buckling",
            "The exact critical strain of the growth-free tube approaches Euler's as (B/L) squared",
        ),
        (
            "tube-growth-buckling",
            "Growth alters buckling: the grown tube's critical strain, from its natural length, against "
            "Euler's strain for its grown shape; hoop growth of the inner layer (tension outside) lowers it, "
            "hoop growth of the outer layer (tension inside) raises it",
        ),
    ),
}

_TEMPLATE = Path(__file__).resolve().parents[1] / "docs" / "template" / "derivations.tex"


# ============================================================================ verifying, in parallel
@dataclass(frozen=True)
class Outcome:
    """One record verified: its step checks, its numeric checks, and its agreement with the print."""

    label: str
    steps: tuple[StepCheck, ...]
    verification: Verification
    agrees: bool
    conclusion: StepCheck

    @property
    def consistent(self) -> bool:
        """The verdict matches the comparison with the print (an erratum must disagree; a derived
        result has no print to agree with)."""
        verdict = chapter[self.label].verdict
        if verdict == "derived":
            return not self.agrees
        return self.agrees == (verdict in ("agrees", "definition", "ambiguous"))

    @property
    def ok(self) -> bool:
        """Consistent, every step verified, the last step the result, and every check passed."""
        return (
            self.consistent
            and all(s.passed for s in self.steps)
            and self.conclusion.passed
            and self.verification.passed
        )


def _outcome(label: str) -> Outcome:
    d = chapter[label]
    verification = d.check() if d.checks else Verification(label, ())
    return Outcome(label, d.verify_steps(), verification, d.agrees_with_printed(), d.verify_conclusion())


def verify_all(
    jobs: int | None = None,
    progress: Callable[[str], None] | None = None,
    labels: list[str] | None = None,
) -> dict[str, Outcome]:
    """Verify every record (steps, conclusion, printed form, numeric checks), in ``jobs`` processes.

    Parameters
    ----------
    jobs : int, optional
        Worker processes; default the number of CPUs (at most 4). 1 runs in this process.
    progress : callable, optional
        Called with the label of each record as it is done.
    labels : list of str, optional
        Only these records (default: every registered one, 1.1–1.64).

    Returns
    -------
    dict
        label → :class:`Outcome`, in chapter order; the records' caches in this process are seeded
        with the results, so that rendering them costs nothing more.
    """
    from ._derivation import remember

    labels = list(labels) if labels is not None else list(chapter.labels())
    workers = jobs if jobs is not None else min(4, os.cpu_count() or 1)
    if workers > 1:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork")) as pool:
            results = pool.map(_outcome, labels, chunksize=1)
            outcomes = {}
            for outcome in results:
                outcomes[outcome.label] = outcome
                if progress:
                    progress(outcome.label)
    else:
        outcomes = {}
        for label in labels:
            outcomes[label] = _outcome(label)
            if progress:
                progress(label)
    for label, outcome in outcomes.items():
        remember(chapter[label], outcome.steps, outcome.agrees, outcome.conclusion)
    return outcomes


# ============================================================================ records as data
def verification_record(
    d: Derivation, verification: Verification, conclusion: StepCheck | None = None
) -> dict[str, Any]:
    """The JSON record of one result, as ``morphosym verify --json`` writes it."""
    steps = d.verify_steps()
    conclusion = conclusion or d.verify_conclusion()
    return {
        "label": d.label,
        "title": d.title,
        "section": d.section,
        "verdict": d.verdict,
        "printed_agrees": None if d.printed is None else d.agrees_with_printed(),
        "steps": [{"index": s.index, "status": s.status} for s in steps],
        "conclusion": {"status": conclusion.status, "passed": conclusion.passed},
        "checks": [r.as_dict() for r in verification.reports],
    }


def _shown(d: Derivation) -> sp.Basic:
    return d.display if d.display is not None else d.result


def errata_records(records: Iterable[Derivation] | None = None) -> list[dict[str, str]]:
    """Every erratum and ambiguous print: what the chapter prints, what holds, and why."""
    out = []
    for d in records if records is not None else chapter:
        if d.verdict not in ("erratum", "ambiguous"):
            continue
        corrected = d.reading if d.verdict == "ambiguous" and d.reading is not None else _shown(d)
        out.append(
            {
                "label": d.label,
                "title": d.title,
                "section": d.section,
                "kind": d.verdict,
                "printed": pretty(d.printed)
                if len(latex(d.printed)) < _typeset.TOO_LONG
                else "(see the record)",
                "printed_latex": latex(d.printed),
                "derived": pretty(corrected),
                "derived_latex": latex(corrected),
                "note": d.note,
            }
        )
    return out


def errata_markdown(errata: list[dict[str, str]]) -> str:
    """The errata as a Markdown document."""
    lines = [
        "# Errata of the chapter, as found by morphosym",
        "",
        "Each entry: the label, what the chapter prints, what the derivation gives, and why. "
        "Damage done by the text extraction is not listed here (it is noted in each record).",
        "",
    ]
    for entry in errata:
        lines += [
            f"## ({entry['label']}) {entry['title']}",
            "",
            f"Section {entry['section']}, {entry['kind']}.",
            "",
            "Printed:",
            "",
            "```text",
            entry["printed"],
            "```",
            "",
            "Derived:" if entry["kind"] == "erratum" else "Reading taken:",
            "",
            "```text",
            entry["derived"],
            "```",
            "",
            entry["note"],
            "",
        ]
    return "\n".join(lines)


# ============================================================================ LaTeX
def _display(tex: str) -> str:
    return f"\\[ {tex} \\]"


def _fmt(value: float) -> str:
    """A relative error as LaTeX math: 5.0 \\times 10^{-16}, 0, or \\infty."""
    if value == 0:
        return "0"
    if value != value or value in (float("inf"), float("-inf")):
        return r"\infty"
    mantissa, exponent = f"{value:.1e}".split("e")
    return f"{mantissa}\\times 10^{{{int(exponent)}}}"


def _step_lines(d: Derivation, checks: dict[int, StepCheck]) -> list[str]:
    """The derivation as numbered steps; the last one, the result, boxed and tagged."""
    out = [r"\paragraph{Derivation}", r"\begin{enumerate}"]
    for i, step in enumerate(d.steps, start=1):
        status = checks[i].status if i in checks else ""
        out.append(f"  \\item {prose_latex(step.reason, d.section, d.label)} \\hfill{{\\small [{status}]}}")
        if i == len(d.steps):
            tex, entrywise = _typeset.result_math(d)
            out += [
                r"  \begin{equation}",
                f"    \\boxed{{{tex}}} \\tag{{{d.label}}}",
                r"  \end{equation}",
            ]
            if entrywise or _typeset.step_math(step)[1]:
                out.append(f"  ({_typeset.ENTRYWISE}.)")
            continue
        tex, entrywise = _typeset.step_math(step)
        out.append(f"  {_display(tex)}")
        if entrywise:
            out.append(f"  ({_typeset.ENTRYWISE}.)")
    out.append(r"\end{enumerate}")
    return out


#: the figures drawn at full width (two or three panels); the others are one column wide
_FULL_WIDTH = frozenset({"1.3", "1.5"})


def figures_after(label: str) -> list[tuple[str, str]]:
    """The figures drawn after the result ``label``: (name, caption) pairs, for the PDF and the web."""
    spec = FIGURE_AFTER.get(label)
    return [] if spec is None else [spec] if isinstance(spec[0], str) else list(spec)


def _entry(d: Derivation, verification: Verification) -> str:
    checks = {c.index: c for c in d.verify_steps()}
    title = prose_latex(d.title, d.section, d.label)
    out = [
        f"\\subsubsection*{{({d.label}) {title}}}",
        f"\\addcontentsline{{toc}}{{subsubsection}}{{({d.label}) {title}}}",
        f"\\label{{eq:{d.label}}}",
        f"Verdict: \\verdict{{{d.verdict}}}"
        + (f" (see the \\hyperref[err:{d.label}]{{errata}})" if d.verdict in ("erratum", "ambiguous") else "")
        + ".",
    ]
    if d.assumptions:
        out += [r"\paragraph{Assumptions}", r"\begin{itemize}"]
        out += [f"  \\item {prose_latex(a, d.section, d.label)}" for a in d.assumptions]
        out.append(r"\end{itemize}")
    out += _step_lines(d, checks)
    printed = _typeset.printed_math(d)
    if printed is None:
        out += [r"\paragraph{Printed in the chapter} Not printed: derived here (verdict \verdict{derived})."]
    elif d.printed == d.result:
        out += [r"\paragraph{Printed in the chapter} As derived: the same relation."]
    else:
        out += [r"\paragraph{Printed in the chapter}", _display(printed[0])]
        if printed[1]:
            out.append(f"({_typeset.ENTRYWISE}.)")
    if d.reading is not None:
        out += ["Reading taken:", _display(_typeset.math(d.reading))]
    if d.note:
        out.append(f"\\paragraph{{Note}} {prose_latex(d.note, d.section, d.label)}")
    if verification.reports:
        out += [r"\paragraph{Independent check}", r"\begin{itemize}"]
        for report in verification.reports:
            status = "passed" if report.passed else r"\textbf{FAILED}"
            out.append(
                f"  \\item {prose_latex(report.method, d.section, d.label)}: largest relative error "
                f"${_fmt(report.max_rel_error)}$ (tolerance ${_fmt(report.tolerance)}$, {report.precision}), "
                f"{status}."
            )
        out.append(r"\end{itemize}")
    for name, caption in figures_after(d.label):
        width = r"\linewidth" if name in _FULL_WIDTH else r"0.62\linewidth"  # one column: print at its size
        out += [
            r"\begin{figure}[ht]",
            r"  \centering",
            f"  \\includegraphics[width={width}]{{figures/fig-{name}.pdf}}",
            f"  \\caption{{{prose_latex(caption)}.}}",
            r"\end{figure}",
        ]
    return "\n".join(out) + "\n"


def _has_felupe() -> bool:
    try:
        import felupe  # noqa: F401
    except ImportError:
        return False
    return True


def _fe_section() -> str:
    """Verifying a growth FE code: the benchmarks on felupe against the closed forms, if installed."""
    from .fe import BENCHMARKS, _felupe, _report, run_benchmark

    try:
        _felupe()
    except ImportError:
        return _report.latex_section(None)
    return _report.latex_section([run_benchmark(name) for name in BENCHMARKS])


def _errata_section(records: list[Derivation]) -> str:
    out = [
        r"\section*{Errata}",
        r"\addcontentsline{toc}{section}{Errata}",
        r"\label{sec:errata}",
        "What the chapter prints wrong (\\verdict{erratum}) or ambiguously (\\verdict{ambiguous}), with the "
        "derived form. Damage done by the text extraction of the chapter (lost parentheses, primes, "
        "bars and dots) is not an erratum; it is noted in each record.",
    ]
    for d in records:
        if d.verdict not in ("erratum", "ambiguous"):
            continue
        printed = _typeset.printed_math(d)
        corrected = (
            _typeset.math(d.reading)
            if d.verdict == "ambiguous" and d.reading is not None
            else _typeset.result_math(d)[0]
        )
        out += [
            f"\\subsection*{{\\hyperref[eq:{d.label}]{{({d.label})}} "
            f"{prose_latex(d.title, d.section, d.label)}}}",
            f"\\label{{err:{d.label}}}",
            f"\\verdict{{{d.verdict}}}, section {d.section}. Printed:",
            _display(printed[0] if printed else ""),
            "Derived:" if d.verdict == "erratum" else "Reading taken:",
            _display(corrected),
            prose_latex(d.note, d.section, d.label),
        ]
    return "\n".join(out) + "\n"


def _summary(records: list[Derivation], verifications: dict[str, Verification]) -> str:
    counts = {
        v: sum(d.verdict == v for d in records)
        for v in ("agrees", "erratum", "ambiguous", "definition", "derived")
    }
    steps = [c for d in records for c in d.verify_steps()]
    reports = [r for v in verifications.values() for r in v.reports]
    return (
        "\\begin{center}\\begin{minipage}{0.8\\linewidth}\n"
        f"This document holds {len(records)} results of the chapter: {counts['agrees']} agree with the "
        f"printed form, {counts['erratum']} are errata, {counts['ambiguous']} ambiguous, "
        f"{counts['definition']} definitions, and {counts['derived']} are derived here, not printed in "
        f"the chapter. Of their {len(steps)} derivation steps, "
        f"{sum(c.status == 'symbolic' for c in steps)} are verified symbolically, "
        f"{sum(c.status == 'numeric' for c in steps)} by a 30-digit spot check and "
        f"{sum(c.status == 'premise' for c in steps)} are premises; "
        f"{sum(not c.passed for c in steps)} fail; {sum(d.verify_conclusion().passed for d in records)} of "
        f"the {len(records)} derivations end in their result. "
        f"{sum(r.passed for r in reports)} of the {len(reports)} "
        "independent numeric checks pass. Each result carries the chapter's equation number; a claim in "
        "running text takes the number of the equation before it and a letter. The errata are listed "
        "in the section \\hyperref[sec:errata]{Errata}, at the end.\n"
        "\\end{minipage}\\end{center}\n"
    )


def derivations_tex(
    records: list[Derivation], verifications: dict[str, Verification], template: Path | None = None
) -> str:
    """The derivations document: the template filled with a section per chapter section."""
    body: list[str] = []
    current_top, current_sub = "", ""
    for d in records:
        top = ".".join(d.section.split(".")[:2])
        if top != current_top:
            heading = f"{top} {prose_latex(SECTIONS.get(top, top))}"
            body += [f"\\section*{{{heading}}}", f"\\addcontentsline{{toc}}{{section}}{{{heading}}}"]
            current_top, current_sub = top, ""
        if d.section != current_sub and d.section != top:
            heading = f"{d.section} {prose_latex(SECTIONS.get(d.section, d.section))}"
            body += [f"\\subsection*{{{heading}}}", f"\\addcontentsline{{toc}}{{subsection}}{{{heading}}}"]
            current_sub = d.section
        body.append(_entry(d, verifications[d.label]))
    body.append(_fe_section())
    body.append(_errata_section(records))
    source = template or _TEMPLATE
    if not source.is_file():
        raise FileNotFoundError(
            f"the LaTeX template {source} is missing: morphosym build runs from a checkout of the "
            "repository installed with 'pip install -e .' (the template lives in docs/template/)"
        )
    text = source.read_text(encoding="utf-8")
    for marker, value in (
        ("%%VERSION%%", __version__),
        ("%%SUMMARY%%", _summary(records, verifications)),
        ("%%BODY%%", "\n".join(body)),
    ):
        text = text.replace(marker, value)
    return text


# ============================================================================ the build
@dataclass
class BuildResult:
    """What ``build`` wrote: the paths, the number of failures, and whether a PDF was compiled."""

    out: Path
    files: list[Path] = field(default_factory=list)
    failures: int = 0
    pdf: Path | None = None
    message: str = ""
    outcomes: dict[str, Outcome] = field(default_factory=dict)


def _write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def _compile(out: Path, progress: Callable[[str], None]) -> tuple[Path | None, str]:
    env = dict(os.environ, SOURCE_DATE_EPOCH="0", FORCE_SOURCE_DATE="1")
    latexmk, pdflatex = shutil.which("latexmk"), shutil.which("pdflatex")
    if latexmk:
        command = [latexmk, "-pdf", "-interaction=nonstopmode", "-halt-on-error", "-quiet", "derivations.tex"]
    elif pdflatex:
        command = [pdflatex, "-interaction=nonstopmode", "-halt-on-error", "derivations.tex"]
    else:
        return None, (
            "TeX is not installed: wrote derivations.tex but no PDF. Install it with, on Debian or Ubuntu, "
            "'apt-get install texlive-latex-base texlive-latex-recommended lmodern latexmk', then run "
            "'latexmk -pdf derivations.tex' in the build folder (or morphosym build again)."
        )
    runs = 1 if latexmk else 3  # pdflatex alone: three runs settle the contents and the links
    for run in range(runs):
        progress(f"compiling derivations.pdf ({' '.join(Path(command[0]).name.split())}, run {run + 1})")
        result = subprocess.run(command, cwd=out, env=env, capture_output=True, text=True, timeout=900)
        if result.returncode != 0:
            log = (
                (out / "derivations.log").read_text(errors="replace")[-3000:]
                if (out / "derivations.log").exists()
                else ""
            )
            raise RuntimeError(f"LaTeX failed on derivations.tex:\n{result.stdout[-2000:]}\n{log}")
    return out / "derivations.pdf", "compiled derivations.pdf"


def build(
    out: str | Path = "build",
    *,
    pdf: bool = True,
    progress: Callable[[str], None] | None = None,
    jobs: int | None = None,
    outcomes: dict[str, Outcome] | None = None,
) -> BuildResult:
    """Build the derivations document, figures, errata and verification record (1.1–1.64).

    Parameters
    ----------
    out : str or Path
        The folder to write into (created if missing).
    pdf : bool
        Compile ``derivations.pdf`` with latexmk or pdflatex where TeX is installed.
    progress : callable, optional
        Called with a line of progress for each long step (default: print to stderr).
    jobs : int, optional
        Worker processes for the verification (default: the CPUs, at most 4).
    outcomes : dict, optional
        The verification of every record, where it was done already (:func:`verify_all`).

    Returns
    -------
    BuildResult
        The files written, the number of results that fail verification, the PDF (or None and why).
    """
    from .figures import FE_FIGURES, FIGURES, write_figure

    say = progress or (lambda line: print(f"morphosym build: {line}", file=sys.stderr, flush=True))
    folder = Path(out)
    (folder / "figures").mkdir(parents=True, exist_ok=True)
    records = list(chapter)
    result = BuildResult(out=folder)
    say(f"verifying {len(records)} results (steps, printed forms, independent checks)")
    from ._progress import progress as _progress

    if outcomes is None:
        outcomes = verify_all(jobs, progress=_progress(len(records), "verifying", prefix="morphosym build"))
    else:
        from ._derivation import remember

        for label, outcome in outcomes.items():
            remember(chapter[label], outcome.steps, outcome.agrees, outcome.conclusion)
    result.outcomes = outcomes
    verifications = {label: outcome.verification for label, outcome in outcomes.items()}
    json_records = []
    for d in records:
        verification = verifications[d.label]
        record = verification_record(d, verification)
        result.failures += not outcomes[d.label].ok
        json_records.append(record)
    result.files.append(
        _write(folder / "verification.json", json.dumps(json_records, indent=2, ensure_ascii=False) + "\n")
    )
    errata = errata_records(records)
    result.files.append(
        _write(folder / "errata.json", json.dumps(errata, indent=2, ensure_ascii=False) + "\n")
    )
    result.files.append(_write(folder / "errata.md", errata_markdown(errata)))
    for name in FIGURES:
        if name in FE_FIGURES and not _has_felupe():
            continue
        say(f"drawing figure {name}")
        result.files += write_figure(name, folder / "figures")
    say("writing derivations.tex")
    result.files.append(_write(folder / "derivations.tex", derivations_tex(records, verifications)))
    if pdf:
        result.pdf, result.message = _compile(folder, say)
        if result.pdf is not None:
            result.files.append(result.pdf)
    else:
        result.message = "PDF not requested"
    say(result.message)
    return result
