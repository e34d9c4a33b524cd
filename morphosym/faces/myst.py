"""The MyST Markdown writer of a record's outline: the web book's pages and the notebooks' ``show()``.

The same Markdown serves both: Jupyter typesets its ``$$`` blocks and amsmath environments, and the
web book parses notebook outputs as MyST (``nb_render_markdown_format = "myst"`` in ``docs/conf.py``),
so that a record reads the same on a chapter page and in an executed lesson.
"""

from __future__ import annotations

import re

from .._checks import Verification
from .._derivation import Derivation, StepCheck
from ._prose import prose_markdown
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

__all__ = ["anchor", "error_markdown", "math_block", "to_markdown"]


def anchor(label: str) -> str:
    """The HTML anchor of a result: ``eq-1-21a`` for (1.21a), ``eq-t-3`` for (T.3)."""
    return "eq-" + re.sub(r"[^a-z0-9]+", "-", label.lower())


def math_block(tex: str) -> str:
    """A displayed formula as a ``$$`` block."""
    return f"$$\n{tex}\n$$"


def error_markdown(value: float) -> str:
    """A measured relative error as the web book and the notebooks print it: ``4.1e-16``."""
    return f"{value:.1e}"


def _cell(text: str) -> str:
    """Markdown for a table cell: a ``|`` would end the cell, so in mathematics it is ``\\vert``,
    in text an escaped pipe."""
    pieces = text.split("$")
    return "$".join(
        piece.replace("|", r"\vert ") if i % 2 else piece.replace("|", r"\|")
        for i, piece in enumerate(pieces)
    )


def _indented(block: str) -> str:
    return "   " + block.replace("\n", "\n   ")


def to_markdown(
    derivation: Derivation,
    step_checks: tuple[StepCheck, ...] | None = None,
    verification: Verification | None = None,
    *,
    page: bool = False,
) -> str:
    """The record ``derivation`` as MyST Markdown.

    Parameters
    ----------
    derivation : Derivation
        The record.
    step_checks : tuple of StepCheck, optional
        Its step checks (default: verified now).
    verification : Verification, optional
        Its numeric checks' reports (default: the checks are named with their tolerances).
    page : bool
        For a page of the web book: an anchor and a heading, the errata linked, figures as figures.
        Otherwise (a notebook's output) a bold title, and each figure named with its command.

    Returns
    -------
    str
        The Markdown.
    """
    d = derivation

    def prose(text: str) -> str:
        return prose_markdown(text, d.section, d.label)

    lines: list[str] = []
    for part in outline(d, step_checks, verification):
        match part:
            case Heading(label, title, section, verdict):
                if page:
                    lines += [f"({anchor(label)})=", f"### ({label}) {prose(title)}", ""]
                    lines += [f"§{section} · verdict: **{verdict}**", ""]
                    if part.in_errata:
                        lines += [f"See the [errata](errata.md#{anchor('err-' + label)}).", ""]
                else:
                    lines += [f"**({label}) {prose(title)}** — §{section}, verdict: *{verdict}*", ""]
            case Assumptions(items):
                lines += ["**Assumptions**", ""] + [f"- {prose(a)}" for a in items] + [""]
            case ShownStep() as step:
                if step.index == 1:
                    lines += ["**Derivation**", ""]
                lines += [f"{step.index}. {prose(step.reason)} *[{step.status}]* ({prose(step.source)})", ""]
                if step.boxed:
                    # an amsmath environment passed to MathJax as it is (a $$ block with line breaks is
                    # wrapped in split, where a tag is not allowed)
                    boxed = f"\\boxed{{{step.tex}}} \\tag{{{d.label}}}"
                    block = f"\\begin{{equation*}}\n{boxed}\n\\end{{equation*}}"
                else:
                    block = math_block(step.tex)
                lines += [_indented(block), ""]
                if step.entrywise:
                    lines += [f"   *({ENTRYWISE}.)*", ""]
            case Conclusion(status, _):
                lines += [f"The last step is the result (*{status}*).", ""]
            case Printed(kind, _, tex, entrywise):
                if kind == "not printed":
                    lines += ["**Printed in the chapter:** not printed; derived here.", ""]
                elif kind == "same":
                    lines += ["**Printed in the chapter:** as derived, the same relation.", ""]
                else:
                    lines += ["**Printed in the chapter:**", "", math_block(tex), ""]
                    if entrywise:
                        lines += [f"*({ENTRYWISE}.)*", ""]
            case Reading(_, tex):
                lines += ["**Reading taken:**", "", math_block(tex), ""]
            case Note(text):
                lines += [f"**Note.** {prose(text)}", ""]
            case Checks(reports, planned):
                lines += [
                    "**Independent checks**",
                    "",
                    "| method | largest relative error | tolerance | status |",
                    "|---|---|---|---|",
                ]
                for method, tolerance in planned:
                    lines.append(f"| {_cell(prose(method))} | not run here | {tolerance:.0e} | — |")
                for r in reports:
                    status = "passed" if r.passed else "**FAILED**"
                    lines.append(
                        f"| {_cell(prose(r.method))} | {error_markdown(r.max_rel_error)} | {r.tolerance:.0e} "
                        f"({r.precision}) | {status} |"
                    )
                lines.append("")
            case Figure(name, caption):
                if page:
                    figure = f"```{{figure}} figures/fig-{name}.png\n:width: 90%\n\n{prose(caption)}.\n```"
                    lines += [figure, ""]
                else:
                    lines += [f"*Figure.* {prose(caption)} (drawn by `morphosym figure {name}`).", ""]
    return "\n".join(lines)
