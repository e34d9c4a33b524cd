"""The ``morphosym`` command line: list, show, verify, evaluate the chapter's results, draw figures.

Exit status: 0 when all is well; 1 when a step, a conclusion, a check or a mutant fails
(``verify``, ``build``); 2 for bad usage or input (an unknown label, a bad parameter, an output
path that cannot be written); 3 for an internal error (a bug: please report it). A closed output
pipe (``morphosym list | head``) ends the output quietly, with the status of the work done.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ._checks import Verification
from ._derivation import Derivation, UnknownLabelError, chapter
from ._progress import progress as _progress
from .faces.tex import to_latex
from .faces.text import to_text
from .verification import verification_record

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERNAL = 0, 1, 2, 3


class UsageError(Exception):
    """A mistake in the command line: reported on stderr with exit status 2."""


# ------------------------------------------------------------------------------------ output
class _Output:
    """Standard output that survives a reader closing the pipe (``| head``): the rest is dropped."""

    def __init__(self) -> None:
        self.closed = False

    def write(self, text: str) -> None:
        if self.closed:
            return
        try:
            sys.stdout.write(text)
            sys.stdout.flush()
        except BrokenPipeError:
            self.closed = True
            # the reader is gone: point stdout at /dev/null, so that Python's exit flush is silent
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())

    def line(self, text: str = "") -> None:
        self.write(text + "\n")


OUT = _Output()


# ------------------------------------------------------------------------------------ arguments
#: the most worker processes --jobs may ask for (more than any machine's cores would only cost memory)
MAX_JOBS = 256


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number >= 1; got {text!r}") from None
    if not 1 <= value <= MAX_JOBS:
        raise argparse.ArgumentTypeError(f"must be a whole number from 1 to {MAX_JOBS}; got {value}")
    return value


def _writable(folder: Path) -> bool:
    """Whether a file can really be created in ``folder`` (permissions alone do not tell: root may
    write anywhere the bits say, but not into /proc or a read-only mount)."""
    import tempfile

    try:
        with tempfile.TemporaryFile(dir=folder):
            return True
    except OSError:
        return False


def _output_dir(text: str, option: str) -> Path:
    """A folder to write into, created now and probed before any work; nothing on its path may be a
    file."""
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise UsageError(f"{option} must be a folder; {text!r} is a file")
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise UsageError(f"{option} {text!r}: {str(parent)!r} is a file, not a folder")
            break
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise UsageError(f"{option} {text!r}: the folder cannot be created ({error.strerror})") from None
    if not _writable(path):
        raise UsageError(f"{option} {text!r}: the folder cannot be written")
    return path


def _output_file(text: str, option: str) -> Path | None:
    """A file to write, checked before any work: None for ``-`` (standard output)."""
    if text == "-":
        return None
    path = Path(text)
    if path.is_dir():
        raise UsageError(f"{option} must be a file; {text!r} is a folder")
    parent = path.parent
    if not parent.exists():
        raise UsageError(f"{option} {text!r}: the folder {str(parent)!r} does not exist")
    if not parent.is_dir():
        raise UsageError(f"{option} {text!r}: {str(parent)!r} is a file, not a folder")
    if not os.access(parent, os.W_OK) or not _writable(parent):
        raise UsageError(f"{option} {text!r}: the folder {str(parent)!r} cannot be written")
    return path


def _lookup(label: str) -> Derivation:
    try:
        return chapter[label]
    except UnknownLabelError as error:
        raise UsageError(str(error)) from None


def _labels(chosen: Sequence[str]) -> list[str]:
    for label in chosen:
        _lookup(label)
    return list(chosen) or list(chapter.labels())


# ------------------------------------------------------------------------------------ tables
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


def _summary_row(d: Derivation, status: str, ok: bool) -> dict[str, Any]:
    return {"section": d.section, "verdict": d.verdict, "title": d.title, "checks": status, "ok": ok}


def unverified_summary() -> dict[str, dict[str, Any]]:
    """The rows of ``morphosym list`` before any check has run (every record built)."""
    return {d.label: _summary_row(d, _status(d, None), True) for d in chapter}


# ------------------------------------------------------------------------------------ commands
def cmd_list(args: argparse.Namespace) -> int:
    """``morphosym list``: a row per registered result, at once (from the cache where it can)."""
    from . import _cache

    if args.check:
        from .verification import verify_all

        labels = list(chapter.labels())
        outcomes = verify_all(args.jobs, progress=_progress(len(labels), "verifying"))
        records = {
            d.label: _summary_row(d, _status(d, outcomes[d.label].verification), outcomes[d.label].ok)
            for d in chapter
        }
        _cache.store(records, verified=True)
        verified = True
    else:
        cached = _cache.load() or _cache.shipped()  # the shipped summary on a fresh install
        if cached is None:
            records = unverified_summary()
            _cache.store(records, verified=False)
            verified = False
        else:
            records, verified = cached["records"], cached.get("verified", False)
    rows = [(label, r["section"], r["verdict"], r["checks"], r["title"]) for label, r in records.items()]
    OUT.line(_table(rows, ("label", "section", "verdict", "checks", "title")))
    if not verified:
        OUT.line("\n(checks not run: `morphosym verify` runs them, and later lists show the outcome)")
    return EXIT_OK


def cmd_show(args: argparse.Namespace) -> int:
    """``morphosym show LABEL``: the derivation step by step."""
    d = _lookup(args.label)
    steps = d.verify_steps()
    verification = d.check() if args.check and d.checks else None
    if args.latex:
        OUT.write(to_latex(d, steps, verification))
    else:
        OUT.write(to_text(d, steps, verification))
    return EXIT_OK


def cmd_verify(args: argparse.Namespace) -> int:
    """``morphosym verify [LABEL ...]``: every step, conclusion and check; exit 1 if anything fails."""
    json_path = _output_file(args.json, "--json") if args.json else None
    labels = _labels(args.labels)
    if args.mutants:
        return _verify_mutants(args, labels)
    from . import _cache
    from .verification import verify_all

    outcomes = verify_all(args.jobs, progress=_progress(len(labels), "verifying"), labels=labels)
    rows, records, summary = [], [], {}
    failures = 0
    totals = {"checks": 0, "checks_failed": 0, "steps": 0, "steps_failed": 0, "conclusions_failed": 0}
    for label in labels:
        d = chapter[label]
        outcome = outcomes[label]
        steps, verification = outcome.steps, outcome.verification
        step_failures = sum(not s.passed for s in steps)
        check_failures = sum(not r.passed for r in verification.reports)
        totals["checks"] += len(verification.reports)
        totals["checks_failed"] += check_failures
        totals["steps"] += len(steps)
        totals["steps_failed"] += step_failures
        totals["conclusions_failed"] += not outcome.conclusion.passed
        failures += not outcome.ok
        worst = f"{verification.max_rel_error:.1e}" if verification.reports else "-"
        counts = {k: sum(s.status == k for s in steps) for k in ("symbolic", "numeric", "premise")}
        step_text = f"{counts['symbolic']}s {counts['numeric']}n {counts['premise']}p"
        if step_failures:
            step_text += f" {step_failures} FAILED"
        if not outcome.conclusion.passed:
            step_text += " conclusion FAILED"
        verdict = d.verdict if outcome.consistent else f"{d.verdict} (INCONSISTENT)"
        status = _status(d, verification)
        rows.append((label, verdict, step_text, status, worst, "ok" if outcome.ok else "FAIL"))
        records.append(verification_record(d, verification, outcome.conclusion))
        summary[label] = _summary_row(d, status, outcome.ok)
    # the cache behind `list`: these records' statuses, merged into what it holds already
    cached = _cache.load()
    merged = dict(cached["records"]) if cached else {}
    if len(merged) != len(chapter):
        merged = unverified_summary()
    merged.update(summary)
    complete = len(labels) == len(chapter) or bool(cached and cached["verified"])
    _cache.store(merged, verified=complete)
    table = _table(rows, ("label", "verdict", "steps", "checks", "max rel err", "status"))
    counted = {v: sum(chapter[label].verdict == v for label in labels) for v in sorted(set(_verdicts()))}
    verdicts = ", ".join(f"{n} {v}" for v, n in counted.items() if n)
    footer = (
        f"\nverify: {len(rows)} results ({verdicts}), {failures} failing; "
        f"{totals['checks'] - totals['checks_failed']} of {totals['checks']} checks passed; "
        f"{totals['steps'] - totals['steps_failed']} of {totals['steps']} steps verified "
        "(s symbolic, n numeric spot check, p premise); "
        f"{len(rows) - totals['conclusions_failed']} of {len(rows)} derivations end in their result"
    )
    text = json.dumps(records, indent=2, ensure_ascii=False) + "\n"
    if args.json and json_path is None:  # --json -: the JSON on stdout, the table on stderr
        print(table + footer, file=sys.stderr)
        OUT.write(text)
    else:
        OUT.line(table + footer)
        if json_path is not None:
            json_path.write_text(text, encoding="utf-8")
    return EXIT_FAILED if failures else EXIT_OK


def _verdicts() -> tuple[str, ...]:
    from ._derivation import VERDICTS

    return VERDICTS


def _verify_mutants(args: argparse.Namespace, labels: list[str]) -> int:
    from ._mutation import kill_table, mutation_report
    from ._planted import COLUMNS, planted_report, planted_table

    checked = [label for label in labels if chapter[label].checks]
    outcomes = mutation_report(checked, args.jobs, progress=_progress(len(checked), "mutants"))
    rows = kill_table(outcomes)
    OUT.line("Mutants of the results: each must fail one of its record's independent checks")
    OUT.line(_table(rows, ("label", "mutants", "killed", "equivalent", "survived", "conclusion kills")))
    counted = [o for o in outcomes if o.status != "equivalent"]
    killed = sum(o.status == "killed" for o in counted)
    equivalent = len(outcomes) - len(counted)
    share = 100.0 * killed / len(counted) if counted else 100.0
    OUT.line(
        f"\nmutants: {len(outcomes)} over {len(checked)} records; {killed} of {len(counted)} killed by the "
        f"checks ({share:.1f}%), {equivalent} equivalent to the original (not counted)"
    )
    survivors = [o for o in counted if o.status != "killed"]
    for o in survivors:
        OUT.line(f"  SURVIVED {o.label} {o.operator}: {o.by}")
    derived = [label for label in labels if chapter[label].verdict != "definition"]
    planted = planted_report(derived, args.jobs, progress=_progress(len(derived), "plantings"))
    OUT.line("\nPlantings in the derivations: each must be caught by the steps or the conclusion")
    OUT.line(_table(planted_table(planted), COLUMNS))
    differ = [o for o in planted if o.status != "equivalent"]
    caught = sum(o.status == "caught" for o in differ)
    OUT.line(
        f"\nplantings: {len(planted)} over {len(derived)} records; {caught} of {len(differ)} caught by the "
        f"steps or the conclusion, {len(planted) - len(differ)} equivalent to the original (not counted)"
    )
    for o in planted:
        if o.status == "equivalent":
            OUT.line(f"  equivalent {o.label} {o.operator}: {o.why}")
    escaped = [o for o in differ if o.status != "caught"]
    for o in escaped:
        OUT.line(f"  SURVIVED {o.label} {o.operator}: {o.why}")
    if args.json:
        path = _output_file(args.json, "--json")
        document = {
            "mutants": [o.__dict__ for o in outcomes],
            "plantings": [o.as_dict() for o in planted],
        }
        text = json.dumps(document, indent=2, ensure_ascii=False) + "\n"
        if path is None:
            OUT.write(text)
        else:
            path.write_text(text, encoding="utf-8")
    return EXIT_FAILED if survivors or escaped else EXIT_OK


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
    except (ValueError, OverflowError, ArithmeticError) as error:
        raise UsageError(str(error)) from None
    import numpy as np

    array = np.asarray(value, dtype=float)
    if array.ndim == 2:  # a matrix result
        for row in array:
            OUT.line(" ".join(repr(float(x)) for x in row))
    elif array.ndim == 0:
        OUT.line(repr(float(array)))
    else:
        OUT.line(" ".join(repr(float(x)) for x in array.ravel()))
    return EXIT_OK


def cmd_figure(args: argparse.Namespace) -> int:
    """``morphosym figure LABEL [--out DIR]``: write a figure as PNG and PDF."""
    from .faces.figures import FIGURES, write_figure

    if args.label not in FIGURES:
        raise UsageError(f"unknown figure {args.label!r}; choose one of {', '.join(FIGURES)}")
    out = _output_dir(args.out, "--out")
    for path in write_figure(args.label, out):
        OUT.line(str(path))
    return EXIT_OK


def cmd_fe(args: argparse.Namespace) -> int:
    """``morphosym fe [NAME ...]``: the FE benchmarks on felupe against the closed forms."""
    try:
        from . import fe

        fe._felupe()
    except ImportError:
        print('morphosym: the FE benchmarks need felupe: pip install -e ".[fe]"', file=sys.stderr)
        return EXIT_USAGE
    names = args.names or list(fe.BENCHMARKS)
    unknown = [n for n in names if n not in fe.BENCHMARKS]
    if unknown:
        raise UsageError(f"unknown FE benchmark {unknown[0]!r}; choose one of {', '.join(fe.BENCHMARKS)}")
    rows = []
    failed = []
    for name in names:
        print(f"morphosym fe: {name}", file=sys.stderr)
        outcome = fe.run_benchmark(name)
        rows.append(outcome.row())
        if not outcome.passed:
            failed.append(name)
    header = (
        "benchmark",
        "record",
        "quantity",
        "FE (finest mesh, K = 1e6; tube: limit)",
        "closed form",
        "rel. error",
        "observed orders",
        "verdict",
    )
    OUT.line(_table(rows, header))
    if not args.names:  # the whole set: the generated codes too, on the same benchmarks (issue 23)
        from .export._proof import HEADER, recorded

        print("morphosym fe: the generated codes (export proof, kept in the cache)", file=sys.stderr)
        codes = recorded()
        OUT.line("")
        OUT.line("The generated material codes (morphosym export) on the same benchmarks:")
        OUT.line(_table([row.cells() for row in codes], HEADER))
        failed += [f"{row.target} {row.benchmark}" for row in codes if row.verdict == "FAIL"]
    if failed:
        print(f"morphosym fe: beyond its tolerance: {', '.join(failed)}", file=sys.stderr)
        return EXIT_FAILED
    return EXIT_OK


def _grid(items: Sequence[str], names: Sequence[str]) -> dict[str, Any]:
    import numpy as np

    grid: dict[str, Any] = {}
    for item in items:
        name, sep, spec = item.partition("=")
        if not sep or name not in names:
            raise UsageError(
                f"--grid takes name=start:stop:num or name=value with a name of {', '.join(names)}; "
                f"got {item!r}"
            )
        parts = spec.split(":")
        try:
            if len(parts) == 3:
                count = int(parts[2])
                if count < 1 or count > 100_000:
                    raise ValueError
                grid[name] = np.linspace(float(parts[0]), float(parts[1]), count)
            elif len(parts) == 1:
                grid[name] = np.array([float(parts[0])])
            else:
                raise ValueError
        except ValueError:
            raise UsageError(
                f"--grid {name}: expected start:stop:num (num in 1..100000) or a value, got {spec!r}"
            ) from None
    for name in names:  # a parameter left off the grid takes the value 1 (said in the output)
        grid.setdefault(name, np.array([1.0]))
    return grid


def cmd_reference(args: argparse.Namespace) -> int:
    """``morphosym reference LABEL --grid name=start:stop:num ... [--format json|csv] [--out FILE]``."""
    import csv
    import io
    import itertools
    import json

    import numpy as np

    from ._version import __version__
    from .notation import latex

    if args.list:
        rows = [(d.label, ", ".join(d.twin.names), d.title) for d in chapter if d.twin is not None]
        OUT.line(_table(rows, ("label", "parameters", "reference solution")))
        try:
            from . import fe

            OUT.line("")
            OUT.line("FE benchmarks (morphosym fe): " + ", ".join(fe.BENCHMARKS))
        except ImportError:  # pragma: no cover
            pass
        return EXIT_OK
    if not args.label:
        raise UsageError("reference needs a LABEL (or --list)")
    d = _lookup(args.label)
    if d.twin is None:
        raise UsageError(f"{d.label} is a relation without a numeric twin: no reference values")
    out_path = _output_file(args.out, "--out") if args.out else None
    grid = _grid(args.grid, d.twin.names)
    names = list(d.twin.names)
    size = math.prod(len(grid[n]) for n in names)  # counted before a point is built
    if size > 1_000_000:
        raise UsageError(f"the grid has {size} points; at most 1000000")
    points = list(itertools.product(*(grid[n] for n in names)))
    columns = {n: np.array([p[i] for p in points]) for i, n in enumerate(names)}
    try:
        values = np.asarray(d.twin(**columns), dtype=float).reshape(-1)
    except (ValueError, OverflowError, ArithmeticError) as error:
        raise UsageError(str(error)) from None
    reports = d.check() if d.checks else ()
    meta = {
        "label": d.label,
        "title": d.title,
        "equation": latex(d.result),
        "verdict": d.verdict,
        "quantity": str(d.result.lhs),
        "parameters": {p.name: p.meaning or p.name for p in d.twin.parameters},
        "fixed at 1 (not on the grid)": [
            n for n in names if not any(g.split("=")[0] == n for g in args.grid)
        ],
        "units": "any consistent system: the closed form is homogeneous in its parameters' units",
        "checks": [
            {
                "method": r.method,
                "max_rel_error": float(f"{r.max_rel_error:.3e}"),
                "precision": r.precision,
                "passed": r.passed,
            }
            for r in reports
        ],
        "morphosym": __version__,
    }
    if args.format == "json":
        rows = [
            {**{n: float(columns[n][i]) for n in names}, "value": float(values[i])}
            for i in range(len(values))
        ]
        text = json.dumps({**meta, "values": rows}, indent=1) + "\n"
    else:
        buffer = io.StringIO()
        for key, value in meta.items():
            buffer.write(f"# {key}: {json.dumps(value, ensure_ascii=False)}\n")
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow([*names, "value"])
        for i in range(len(values)):
            writer.writerow([repr(float(columns[n][i])) for n in names] + [repr(float(values[i]))])
        text = buffer.getvalue()
    if out_path is not None:
        out_path.write_text(text, encoding="utf-8")
        OUT.line(args.out)
    else:
        OUT.write(text)
    return EXIT_OK


def cmd_build(args: argparse.Namespace) -> int:
    """``morphosym build [--out DIR] [--no-pdf]``: the derivations document, figures, errata, JSON."""
    from .faces.document import build

    out = _output_dir(args.out, "--out")
    result = build(out, pdf=not args.no_pdf, jobs=args.jobs)
    for path in result.files:
        OUT.line(str(path))
    if args.html:
        try:
            from .faces.web import build_html
        except ImportError as error:  # pragma: no cover - without the docs extra
            raise UsageError(
                f'the web book needs the docs extra: pip install -e ".[docs]" ({error})'
            ) from None
        index = build_html(
            out / "html",
            result.outcomes,
            progress=lambda line: print(f"morphosym build: {line}", file=sys.stderr),
        )
        OUT.line(str(index))
    if result.failures:
        print(f"morphosym build: {result.failures} results fail verification", file=sys.stderr)
    return EXIT_FAILED if result.failures else EXIT_OK


def cmd_export(args: argparse.Namespace) -> int:
    """``morphosym export umat|ufl``: growth material code generated from W (1.48, 1.50, 1.51)."""
    from . import export
    from .theory import constitutive

    if args.energy in constitutive.ENERGIES:
        W = constitutive.ENERGIES[args.energy]()
    else:
        try:
            W = constitutive.parse_energy(args.energy)
        except ValueError as error:
            names = ", ".join(constitutive.ENERGIES)
            raise UsageError(
                f"--energy must be one of {names} or an energy such as 'mu/2*(I1 - 3)': {error}"
            ) from None
    if args.target == "proof":
        return _export_proof()
    if args.target == "umat" and args.api is not None:
        raise UsageError("--api is only for the ufl target")
    out = _output_file(args.out, "--out")
    try:
        if args.target == "umat":
            source = export.umat(W, law=args.law)
        else:
            source = export.ufl(W, law=args.law, api=args.api or "dolfinx-0.5")
    except ValueError as error:
        raise UsageError(f"--energy {args.energy!r}: {error}") from None
    if out is None:
        OUT.write(source)
    else:
        out.write_text(source)
        names = ", ".join(export.props(W, args.law))
        if args.law != "prescribed":
            names += ", then optionally m1, m2, m3 (K = k diag(m))"
        print(f"morphosym export: wrote {out} (constants in order: {names})", file=sys.stderr)
    return EXIT_OK


def _export_proof() -> int:
    """``morphosym export proof``: the generated codes on the benchmarks, against the closed forms."""
    from . import export
    from .export._proof import HEADER

    try:
        rows = export.proof(progress=lambda target: print(f"morphosym export: {target}", file=sys.stderr))
    except ImportError as error:  # felupe (the fe extra) for the UMAT's benchmarks
        raise UsageError(f"morphosym export proof needs felupe: pip install -e '.[fe]' ({error})") from None

    OUT.line(_table([row.cells() for row in rows], HEADER))
    failed = [f"{row.target} {row.benchmark}" for row in rows if row.verdict == "FAIL"]
    if failed:
        print(f"morphosym export: beyond its tolerance: {', '.join(failed)}", file=sys.stderr)
        return EXIT_FAILED
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``morphosym`` command."""
    parser = argparse.ArgumentParser(
        prog="morphosym",
        description="The chapter on morphoelasticity, derived and verified.",
        epilog="Exit status: 0 all well, 1 a check (or step, conclusion, mutant) failed, 2 bad usage or "
        "input, 3 an internal error.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    jobs = {
        "type": _positive_int,
        "default": None,
        "help": "worker processes >= 1 (default: the CPUs, at most 4)",
    }
    p = sub.add_parser("list", help="a row per registered result: label, verdict, check status (instant)")
    p.add_argument("--check", action="store_true", help="run every check first (as verify does)")
    p.add_argument("--no-check", action="store_true", help="do not run the checks (the default)")
    p.add_argument("--jobs", **jobs)
    p.set_defaults(run=cmd_list)
    p = sub.add_parser("show", help="a derivation step by step")
    p.add_argument("label", help="chapter equation number, e.g. 1.21 or 1.21a")
    p.add_argument("--latex", action="store_true", help="print LaTeX instead of text")
    p.add_argument("--check", action="store_true", help="also run and report the numeric checks")
    p.set_defaults(run=cmd_show)
    p = sub.add_parser("verify", help="run every step check, conclusion and numeric check")
    p.add_argument("labels", nargs="*", metavar="LABEL", help="only these results (default: all)")
    p.add_argument("--json", metavar="FILE", help="also write the results as JSON (- for standard output)")
    p.add_argument(
        "--mutants",
        action="store_true",
        help="mutate every result (its checks must fail) and plant faked derivations (their steps or "
        "conclusion must fail): two kill tables",
    )
    p.add_argument("--jobs", **jobs)
    p.set_defaults(run=cmd_verify)
    p = sub.add_parser("eval", help="evaluate a result's numeric twin: eval 1.21a sigma_star=2 mu=1")
    p.add_argument("label")
    p.add_argument("params", nargs="*", metavar="name=value", help="comma-separated values for arrays")
    p.set_defaults(run=cmd_eval)
    p = sub.add_parser("figure", help="write a figure as PNG and PDF: 1.3, 1.5 or front-1d")
    p.add_argument("label", help="1.3 (nutrient in spheres), 1.5 (layered tumour), front-1d (1D front)")
    p.add_argument("--out", default=".", metavar="DIR", help="output folder (default: .)")
    p.set_defaults(run=cmd_figure)
    p = sub.add_parser(
        "fe", help="the FE benchmarks on felupe (pip install -e '.[fe]') against the closed forms"
    )
    p.add_argument("names", nargs="*", help="benchmarks (default: all)")
    p.set_defaults(run=cmd_fe)
    p = sub.add_parser(
        "reference", help="a closed form's values on a grid, with its checks' errors, for FE codes"
    )
    p.add_argument("label", nargs="?", help="a registered label, e.g. 1.19")
    p.add_argument(
        "--grid", action="append", default=[], help="name=start:stop:num or name=value, per parameter"
    )
    p.add_argument("--format", choices=("json", "csv"), default="json")
    p.add_argument("--out", help="write to FILE instead of stdout")
    p.add_argument("--list", action="store_true", help="name the reference solutions and FE benchmarks")
    p.set_defaults(run=cmd_reference)
    p = sub.add_parser("export", help="growth material code from W: an Abaqus UMAT or UFL for FEniCSx")
    p.add_argument(
        "target",
        choices=("umat", "ufl", "proof"),
        help="umat (Fortran 90), ufl (a Python module), or proof (run them on the benchmarks)",
    )
    p.add_argument(
        "--energy", default="neo-hookean", help="neo-hookean, mooney-rivlin, gent, fung or W as text"
    )
    p.add_argument("--law", choices=("prescribed", "cauchy", "eshelby"), default="cauchy", help="growth")
    p.add_argument("--api", choices=("dolfinx-0.5", "basix"), help="ufl only (default dolfinx-0.5)")
    p.add_argument("--out", default="-", metavar="FILE", help="output file (default: standard output)")
    p.set_defaults(run=cmd_export)
    p = sub.add_parser("build", help="the derivations document (LaTeX, PDF), figures, errata and JSON")
    p.add_argument("--out", default="build", metavar="DIR", help="output folder (default: build)")
    p.add_argument("--no-pdf", action="store_true", help="write the .tex but do not compile it")
    p.add_argument(
        "--html", action="store_true", help="also the web book in DIR/html (Sphinx, warnings as errors)"
    )
    p.add_argument("--jobs", **jobs)
    p.set_defaults(run=cmd_build)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status (see the module docstring)."""
    OUT.closed = False
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exit_:  # argparse: --help (0) or a usage error (2)
        return int(exit_.code or 0)
    try:
        return int(args.run(args))
    except UsageError as error:
        print(f"morphosym: error: {error}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("morphosym: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        OUT.closed = True
        return EXIT_OK
    except Exception as error:  # a bug: one line, no traceback, its own status
        print(
            f"morphosym: internal error: {type(error).__name__}: {error} (please report it)", file=sys.stderr
        )
        return EXIT_INTERNAL


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
