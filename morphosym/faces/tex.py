"""The LaTeX writer of a record's outline: the record's entry in the derivations PDF, and
``morphosym show --latex``."""

from __future__ import annotations

from .._checks import Verification
from .._derivation import Derivation, StepCheck
from ..contents import FULL_WIDTH
from ._prose import prose_latex
from ._typeset import ENTRYWISE
from .outline import (
    Assumptions,
    Checks,
    Conclusion,
    Figure,
    Heading,
    Note,
    Printed,
    Reading,
    ShownStep,
    outline,
)

__all__ = ["display", "error_tex", "to_latex"]


def display(tex: str) -> str:
    """A displayed formula: ``\\[ … \\]``."""
    return f"\\[ {tex} \\]"


def error_tex(value: float) -> str:
    """A relative error as LaTeX math: 5.0 \\times 10^{-16}, 0, or \\infty."""
    if value == 0:
        return "0"
    if value != value or value in (float("inf"), float("-inf")):
        return r"\infty"
    mantissa, exponent = f"{value:.1e}".split("e")
    return f"{mantissa}\\times 10^{{{int(exponent)}}}"


def _steps(steps: list[ShownStep], label: str, prose) -> list[str]:
    out = [r"\paragraph{Derivation}", r"\begin{enumerate}"]
    for step in steps:
        out.append(
            f"  \\item {prose(step.reason)} \\hfill{{\\small [{step.status}]}}\\\\ "
            f"{{\\small\\emph{{{prose(step.source)}}}}}"
        )
        if step.boxed:
            out += [r"  \begin{equation}", f"    \\boxed{{{step.tex}}} \\tag{{{label}}}", r"  \end{equation}"]
        else:
            out.append(f"  {display(step.tex)}")
        if step.entrywise:
            out.append(f"  ({ENTRYWISE}.)")
    out.append(r"\end{enumerate}")
    return out


def to_latex(
    derivation: Derivation,
    step_checks: tuple[StepCheck, ...] | None = None,
    verification: Verification | None = None,
    conclusion: StepCheck | None = None,
) -> str:
    """The record ``derivation`` as its entry in the derivations document.

    Parameters
    ----------
    derivation : Derivation
        The record.
    step_checks, conclusion : optional
        Its step and conclusion checks (default: verified now).
    verification : Verification, optional
        Its numeric checks' reports (default: the checks are named with their tolerances).

    Returns
    -------
    str
        A LaTeX fragment (the document's macros: ``\\verdict``, hyperref), ending in a newline.
    """
    d = derivation
    parts = outline(d, step_checks, verification, conclusion)

    def prose(text: str) -> str:
        return prose_latex(text, d.section, d.label)

    out: list[str] = []
    steps = [p for p in parts if isinstance(p, ShownStep)]
    for part in parts:
        match part:
            case Heading(label, title, _, verdict):
                title = prose(title)
                errata = f" (see the \\hyperref[err:{label}]{{errata}})" if part.in_errata else ""
                out += [
                    f"\\subsubsection*{{({label}) {title}}}",
                    f"\\addcontentsline{{toc}}{{subsubsection}}{{({label}) {title}}}",
                    f"\\label{{eq:{label}}}",
                    f"Verdict: \\verdict{{{verdict}}}{errata}.",
                ]
            case Assumptions(items):
                out += [r"\paragraph{Assumptions}", r"\begin{itemize}"]
                out += [f"  \\item {prose(a)}" for a in items]
                out.append(r"\end{itemize}")
            case ShownStep() if part is steps[0]:
                out += _steps(steps, d.label, prose)
            case ShownStep():
                pass
            case Conclusion(status, _):
                out.append(f"The last step is the result ({status}).")
            case Printed(kind, _, tex, entrywise):
                if kind == "not printed":
                    out.append(r"\paragraph{Printed in the chapter} Not printed: derived here")
                    out[-1] += r" (verdict \verdict{derived})."
                elif kind == "same":
                    out.append(r"\paragraph{Printed in the chapter} As derived: the same relation.")
                else:
                    out += [r"\paragraph{Printed in the chapter}", display(tex)]
                    if entrywise:
                        out.append(f"({ENTRYWISE}.)")
            case Reading(_, tex):
                out += ["Reading taken:", display(tex)]
            case Note(text):
                out.append(f"\\paragraph{{Note}} {prose(text)}")
            case Checks(reports, planned):
                out += [r"\paragraph{Independent checks}", r"\begin{itemize}"]
                for method, tolerance in planned:
                    tolerance_tex = error_tex(tolerance)
                    out.append(f"  \\item {prose(method)} (tolerance ${tolerance_tex}$; not run here).")
                for report in reports:
                    status = "passed" if report.passed else r"\textbf{FAILED}"
                    out.append(
                        f"  \\item {prose(report.method)}: largest relative error "
                        f"${error_tex(report.max_rel_error)}$ (tolerance ${error_tex(report.tolerance)}$, "
                        f"{report.precision}), {status}."
                    )
                out.append(r"\end{itemize}")
            case Figure(name, caption):
                width = r"\linewidth" if name in FULL_WIDTH else r"0.62\linewidth"  # one column: its size
                out += [
                    r"\begin{figure}[H]",  # here, after its record (a float could land in the next)
                    r"  \centering",
                    f"  \\includegraphics[width={width}]{{figures/fig-{name}.pdf}}",
                    f"  \\caption{{{prose_latex(caption)}.}}",
                    r"\end{figure}",
                ]
    return "\n".join(out) + "\n"
