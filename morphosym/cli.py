"""The ``morphosym`` command line: list, show, verify, evaluate the chapter's results, draw figures.

Exit status: 0 on success, 1 when a check or a step fails (``verify``), 2 for a usage error (an
unknown label, a bad parameter).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from typing import Any

from ._checks import Verification
from ._derivation import Derivation, UnknownLabelError, chapter
from ._printing import to_latex, to_text
from .document import verification_record


class UsageError(Exception):
    """A mistake in the command line: reported on stderr with exit status 2."""


def _lookup(label: str) -> Derivation:
    try:
        return chapter[label]
    except UnknownLabelError as error:
        raise UsageError(str(error)) from None


def _status(derivation: Derivation, verification: Verification | None) -> str:
    if not derivation.checks:
        return "no check (definition)" if derivation.verdict == "definition" else "no check"
    if verification is None:
        return f"{len(derivation.checks)} check(s), not run"
    passed = sum(r.passed for r in verification.reports)
    word = "passed" if verification.passed else "FAILED"
    return f"{word} {passed}/{len(verification.reports)}"


def _table(rows: Sequence[Sequence[str]], header: Sequence[str]) -> str:
    widths = [max(len(str(r[i])) for r in [header, *rows]) for i in range(len(header))]
    lines = ["  ".join(str(h).ljust(w) for h, w in zip(header, widths, strict=True)).rstrip()]
    lines.append("  ".join("-" * w for w in widths))
    lines += ["  ".join(str(c).ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in rows]
    return "\n".join(lines)


def cmd_list(args: argparse.Namespace) -> int:
    """``morphosym list``: a row per registered result."""
    from .document import verify_all

    outcomes = {} if args.no_check else verify_all(args.jobs)
    rows = []
    for d in chapter:
        verification = outcomes[d.label].verification if d.label in outcomes else None
        rows.append((d.label, d.section, d.verdict, _status(d, verification), d.title))
    print(_table(rows, ("label", "section", "verdict", "checks", "title")))
    return 0


def cmd_show(args: argparse.Namespace) -> int:
    """``morphosym show LABEL``: the derivation step by step."""
    d = _lookup(args.label)
    steps = d.verify_steps()
    if args.latex:
        sys.stdout.write(to_latex(d, steps))
    else:
        sys.stdout.write(to_text(d, steps, d.check() if args.check else None))
    return 0


def cmd_verify(args: argparse.Namespace) -> int:
    """``morphosym verify``: every step and every check; exit 1 if anything fails."""
    rows, records = [], []
    failures = 0
    totals = {"checks": 0, "checks_failed": 0, "steps": 0, "steps_failed": 0}
    from .document import verify_all

    outcomes = verify_all(args.jobs)
    for d in chapter:
        steps = d.verify_steps()  # seeded by verify_all: no work here
        outcome = outcomes[d.label]
        verification, consistent = outcome.verification, outcome.consistent
        step_failures = sum(not s.passed for s in steps)
        check_failures = sum(not r.passed for r in verification.reports)
        totals["checks"] += len(verification.reports)
        totals["checks_failed"] += check_failures
        totals["steps"] += len(steps)
        totals["steps_failed"] += step_failures
        ok = outcome.ok
        failures += not ok
        worst = f"{verification.max_rel_error:.1e}" if verification.reports else "-"
        counts = {k: sum(s.status == k for s in steps) for k in ("symbolic", "numeric", "premise")}
        step_text = f"{counts['symbolic']}s {counts['numeric']}n {counts['premise']}p"
        if step_failures:
            step_text += f" {step_failures} FAILED"
        rows.append(
            (
                d.label,
                d.verdict if consistent else f"{d.verdict} (INCONSISTENT)",
                step_text,
                _status(d, verification),
                worst,
                "ok" if ok else "FAIL",
            )
        )
        records.append(verification_record(d, verification))
    print(_table(rows, ("label", "verdict", "steps", "checks", "max rel err", "")))
    print(
        f"\nverify: {len(rows)} results, {failures} failing; "
        f"{totals['checks'] - totals['checks_failed']} of {totals['checks']} checks passed; "
        f"{totals['steps'] - totals['steps_failed']} of {totals['steps']} steps verified "
        "(s symbolic, n numeric spot check, p premise)"
    )
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump(records, handle, indent=2, ensure_ascii=False)
            handle.write("\n")
    return 1 if failures else 0


def _parse_value(text: str) -> Any:
    if "," in text:
        return [_parse_value(part) for part in text.split(",")]
    try:
        return float(text)
    except ValueError:
        raise UsageError(f"not a number: {text!r}") from None


def cmd_eval(args: argparse.Namespace) -> int:
    """``morphosym eval LABEL name=value ...``: evaluate a result's numeric twin."""
    d = _lookup(args.label)
    if d.twin is None:
        raise UsageError(f"{d.label} is a relation without a numeric twin")
    params = {}
    for item in args.params:
        name, sep, value = item.partition("=")
        if not sep:
            raise UsageError(f"parameters are name=value; got {item!r} (expected {', '.join(d.twin.names)})")
        params[name] = _parse_value(value)
    try:
        value = d.twin(**params)
    except ValueError as error:
        raise UsageError(str(error)) from None
    print(value if isinstance(value, float) else " ".join(repr(float(v)) for v in value))
    return 0


def cmd_figure(args: argparse.Namespace) -> int:
    """``morphosym figure LABEL [--out DIR]``: write a figure as PNG and PDF."""
    from .figures import FIGURES, write_figure

    if args.label not in FIGURES:
        raise UsageError(f"unknown figure {args.label!r}; choose one of {', '.join(FIGURES)}")
    for path in write_figure(args.label, args.out):
        print(path)
    return 0


def cmd_build(args: argparse.Namespace) -> int:
    """``morphosym build [--out DIR] [--no-pdf]``: the derivations document, figures, errata, JSON."""
    from .document import build

    result = build(args.out, pdf=not args.no_pdf, jobs=args.jobs)
    for path in result.files:
        print(path)
    if result.failures:
        print(f"morphosym build: {result.failures} results fail verification", file=sys.stderr)
    return 1 if result.failures else 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``morphosym`` command."""
    parser = argparse.ArgumentParser(
        prog="morphosym", description="The chapter on morphoelasticity, derived and verified."
    )
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("list", help="a row per registered result: label, verdict, check status")
    p.add_argument("--no-check", action="store_true", help="do not run the numeric checks")
    p.add_argument("--jobs", type=int, default=None, help="worker processes (default: the CPUs, at most 4)")
    p.set_defaults(run=cmd_list)
    p = sub.add_parser("show", help="a derivation step by step")
    p.add_argument("label", help="chapter equation number, e.g. 1.21 or 1.21a")
    p.add_argument("--latex", action="store_true", help="print LaTeX instead of text")
    p.add_argument("--check", action="store_true", help="also run and report the numeric checks")
    p.set_defaults(run=cmd_show)
    p = sub.add_parser("verify", help="run every step check and numeric check")
    p.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    p.add_argument("--jobs", type=int, default=None, help="worker processes (default: the CPUs, at most 4)")
    p.set_defaults(run=cmd_verify)
    p = sub.add_parser("eval", help="evaluate a result's numeric twin: eval 1.21a sigma_star=2 mu=1")
    p.add_argument("label")
    p.add_argument("params", nargs="*", metavar="name=value", help="comma-separated values for arrays")
    p.set_defaults(run=cmd_eval)
    p = sub.add_parser("figure", help="write a figure as PNG and PDF: 1.3, 1.5 or front-1d")
    p.add_argument("label", help="1.3 (nutrient in spheres), 1.5 (layered tumour), front-1d (1D front)")
    p.add_argument("--out", default=".", metavar="DIR", help="output directory (default: .)")
    p.set_defaults(run=cmd_figure)
    p = sub.add_parser("build", help="the derivations document (LaTeX, PDF), figures, errata and JSON")
    p.add_argument("--out", default="build", metavar="DIR", help="output directory (default: build)")
    p.add_argument("--no-pdf", action="store_true", help="write the .tex but do not compile it")
    p.add_argument("--jobs", type=int, default=None, help="worker processes (default: the CPUs, at most 4)")
    p.set_defaults(run=cmd_build)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args))
    except UsageError as error:
        print(f"morphosym: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
