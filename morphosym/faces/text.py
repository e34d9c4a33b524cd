"""The terminal's writer of a record's outline (``morphosym show``), in the chapter's Unicode notation."""

from __future__ import annotations

import textwrap

from .._checks import Verification
from .._derivation import Derivation, StepCheck
from ..notation import pretty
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

__all__ = ["error_text", "to_text"]


def _indent(block: str, prefix: str) -> str:
    return "\n".join(prefix + line if line.strip() else line for line in block.splitlines())


def _wrap(text: str, prefix: str) -> str:
    """Prose filled to the terminal's width; a list item's continuation lines are indented under it."""
    rest = " " * len(prefix)
    return "\n".join(
        textwrap.fill(paragraph, width=96, initial_indent=prefix, subsequent_indent=rest)
        for paragraph in text.split("\n")
    )


def error_text(value: float) -> str:
    """A measured relative error as the terminal prints it: ``4.12e-16``."""
    return f"{value:.2e}"


def _part(part: object) -> list[str]:
    match part:
        case Heading(label, title, section, verdict):
            return [f"({label}) {title}    [§{section}]", f"verdict: {verdict}", ""]
        case Assumptions(items):
            return ["Assumptions", *(_wrap(a, "  - ") for a in items), "", "Steps"]
        case ShownStep() as step:
            lines = [
                f"  {step.index}. {step.reason}  [{step.source}]",
                _indent(pretty(step.relation), "       "),
            ]
            if step.status:
                lines.append(f"       [{step.status}: {step.detail}]")
            if step.entrywise:
                lines.append("       [checked entry by entry in general 3×3 matrices]")
            return lines
        case Conclusion(status, _):
            return [f"       [the last step is the result: {status}]"]
        case Printed(kind, relation, _, _):
            if kind == "not printed":
                return ["Printed in the chapter", "  not printed: derived here (verdict derived)"]
            if kind == "same":
                return ["Printed in the chapter", "  as derived: the same relation"]
            return ["Printed in the chapter", _indent(pretty(relation), "  ")]
        case Reading(relation, _):
            return ["Reading taken", _indent(pretty(relation), "  ")]
        case Note(text):
            return ["", "Note", _wrap(text, "  ")]
        case Checks(reports, planned):
            lines = ["", "Independent checks"]
            lines += [f"  - {method} (tolerance {tol:.0e}; not run here)" for method, tol in planned]
            for r in reports:
                status = "passed" if r.passed else "FAILED"
                lines.append(
                    f"  - {r.method}: max rel. error {error_text(r.max_rel_error)} "
                    f"(tolerance {r.tolerance:.0e}, {r.precision}) {status}"
                )
                if r.failure and not r.passed:
                    lines.append(_wrap(r.failure, "      "))
                if r.details:
                    lines.append(_indent(r.details, "      "))
            return lines
        case Figure(name, caption):
            return ["", f"Figure {name}: {caption} (draw it: morphosym figure {name})"]
    raise TypeError(f"no text for the part {part!r}")


def to_text(
    derivation: Derivation,
    step_checks: tuple[StepCheck, ...] | None = None,
    verification: Verification | None = None,
) -> str:
    """The record ``derivation`` step by step, readable in a terminal.

    Parameters
    ----------
    derivation : Derivation
        The record.
    step_checks : tuple of StepCheck, optional
        Its step checks (default: verified now).
    verification : Verification, optional
        Its numeric checks' reports (default: the checks are named, not run).

    Returns
    -------
    str
        The text, ending in a newline.
    """
    parts = outline(derivation, step_checks, verification)
    lines: list[str] = []
    if not any(isinstance(p, Assumptions) for p in parts):
        parts = (parts[0], Assumptions(()), *parts[1:])
    for part in parts:
        if isinstance(part, Assumptions) and not part.items:
            lines.append("Steps")
            continue
        lines += _part(part)
        if isinstance(part, Conclusion):
            result = next(p.result for p in parts if isinstance(p, ShownStep) and p.boxed)
            lines += ["", "Result", _indent(pretty(result), "  "), ""]
    return "\n".join(lines) + "\n"
