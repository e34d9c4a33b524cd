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
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from .._checks import Verification
from .._derivation import Derivation, chapter
from .._version import __version__
from ..contents import FIGURE_AFTER, SECTIONS, figures_after
from ..verification import (
    Outcome,
    errata_markdown,
    errata_records,
    seed,
    verification_record,
    verify_all,
)
from ._prose import prose_latex
from .outline import erratum
from .tex import display as _display
from .tex import to_latex

__all__ = [
    "FIGURE_AFTER",
    "SECTIONS",
    "BuildResult",
    "Outcome",
    "build",
    "derivations_tex",
    "errata_markdown",
    "errata_records",
    "figures_after",
    "verification_record",
    "verify_all",
]  # the verifier and the table of contents live in morphosym.verification and .contents; kept here

_TEMPLATE = Path(__file__).resolve().parents[2] / "docs" / "template" / "derivations.tex"


# ============================================================================ LaTeX
def _has_felupe() -> bool:
    try:
        import felupe  # noqa: F401
    except ImportError:
        return False
    return True


def _fe_section() -> str:
    """Verifying a growth FE code: the benchmarks on felupe against the closed forms, if installed."""
    from ..fe import BENCHMARKS, _felupe, run_benchmark
    from . import fe_report as _report

    try:
        _felupe()
    except ImportError:
        return _report.latex_section(None)
    return _report.latex_section([run_benchmark(name) for name in BENCHMARKS])


def _export_section() -> str:
    """Taking the laws to your FE code: the generated UMAT and UFL modules on the benchmarks."""
    from ..export._proof import recorded
    from . import export_report

    return export_report.latex_section(recorded())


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
        entry = erratum(d)
        if entry is None:
            continue
        out += [
            f"\\subsection*{{\\hyperref[eq:{d.label}]{{({d.label})}} "
            f"{prose_latex(d.title, d.section, d.label)}}}",
            f"\\label{{err:{d.label}}}",
            f"\\verdict{{{d.verdict}}}, section {d.section}. Printed:",
            _display(entry.printed_tex),
            f"{entry.corrected_name}:",
            _display(entry.corrected_tex),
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
        body.append(to_latex(d, d.verify_steps(), verifications[d.label]))
    body.append(_fe_section())
    body.append(_export_section())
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
    """Build the derivations document, figures, errata and verification record.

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
    from .._progress import progress as _progress

    if outcomes is None:
        outcomes = verify_all(jobs, progress=_progress(len(records), "verifying", prefix="morphosym build"))
    else:
        seed(outcomes)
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
