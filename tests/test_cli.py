"""The command line: list, show, verify (with JSON and mutants), eval, figure, and its exit statuses.

Exit status: 0 all well, 1 a check failed, 2 bad usage or input, 3 an internal error; a closed
pipe ends the output quietly. Every test that verifies does so on a few fast records: the whole
registry is verified by the document's build (tests/test_document.py) and by CI.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from morphosym import chapter, cli
from morphosym.cli import main

FEW = ["1.2", "1.3a", "1.18", "1.35a"]  # fast records, one of them an erratum


@pytest.fixture(autouse=True)
def _own_cache(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("MORPHOSYM_CACHE", str(tmp_path / "cache"))


def run(*args: str, cache: Path | None = None) -> subprocess.CompletedProcess[str]:
    env = None
    if cache is not None:
        import os

        env = {**os.environ, "MORPHOSYM_CACHE": str(cache)}
    return subprocess.run(
        [sys.executable, "-m", "morphosym", *args], capture_output=True, text=True, timeout=300, env=env
    )


def test_list_has_a_row_per_result_without_running_checks(capsys, monkeypatch) -> None:
    monkeypatch.setattr(
        "morphosym.verification.verify_all", lambda *a, **k: pytest.fail("list ran the checks")
    )
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    rows = [row for row in out.splitlines()[2:] if row and not row.startswith("(")]
    assert [row.split()[0] for row in rows] == list(chapter.labels())
    assert {"erratum", "ambiguous", "definition", "derived", "agrees"} <= set(out.split())
    assert "checks not run" in out
    assert main(["list"]) == 0  # the second time from the cache: the same table
    assert capsys.readouterr().out == out


def test_the_shipped_summary_is_that_of_this_source() -> None:
    """A fresh install lists from the summary shipped with the package (no records built): it must
    be the summary of exactly this source, row for row."""
    from morphosym import _cache

    shipped = _cache.shipped()
    assert shipped is not None, "morphosym/_registry.json is stale: run python -m morphosym._ship"
    assert shipped["records"] == cli.unverified_summary()


def test_a_fresh_install_lists_from_the_shipped_summary(capsys, monkeypatch) -> None:
    from morphosym import _cache

    summary = {"source": _cache.source_key(), "records": cli.unverified_summary()}
    monkeypatch.setattr(_cache, "shipped", lambda: summary)
    monkeypatch.setattr(cli, "unverified_summary", lambda: pytest.fail("it built the records"))
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    assert [row.split()[0] for row in out.splitlines()[2:] if row and not row.startswith("(")] == list(
        chapter.labels()
    )
    assert "checks not run" in out


def test_verify_fills_the_cache_that_list_shows(capsys) -> None:
    assert main(["verify", *FEW]) == 0
    capsys.readouterr()
    assert main(["list"]) == 0
    rows = {row.split()[0]: row for row in capsys.readouterr().out.splitlines()[2:] if row.strip()}
    assert "passed 1/1" in rows["1.2"] and "not run" in rows["1.21a"]


def test_show_text_and_latex(capsys) -> None:
    assert main(["show", "1.21"]) == 0
    text = capsys.readouterr().out
    assert "(1.21)" in text and "erratum" in text and "Steps" in text and "[symbolic" in text
    assert "the last step is the result" in text
    assert main(["show", "1.21a", "--latex"]) == 0
    tex = capsys.readouterr().out
    assert "\\tag{1.21a}" in tex and "\\boxed{" in tex and "\\alpha^{*}" in tex
    # without --check the checks are named, as on every face, but not run
    assert "not run here" in tex and "largest relative error" not in tex
    assert main(["show", "1.21a", "--latex", "--check"]) == 0
    checked = capsys.readouterr().out
    assert "Independent checks" in checked and "largest relative error" in checked
    assert "not run here" not in checked


def test_show_with_checks(capsys) -> None:
    assert main(["show", "1.5b", "--check"]) == 0
    out = capsys.readouterr().out
    assert "passed" in out and "order" in out and "float64" in out


def test_verify_writes_json(tmp_path, capsys) -> None:
    target = tmp_path / "verification.json"
    assert main(["verify", *FEW, "--json", str(target)]) == 0
    out = capsys.readouterr().out
    assert out.strip().splitlines()[-1].startswith("verify: 4 results")
    assert "status" in out.splitlines()[0]  # every column has a header
    records = json.loads(target.read_text())
    assert [r["label"] for r in records] == FEW
    for record in records:
        assert set(record) >= {"label", "title", "verdict", "checks", "conclusion"}
        for check in record["checks"]:
            assert set(check) >= {"method", "max_rel_error", "tolerance", "passed", "precision"}
            assert check["passed"] and check["max_rel_error"] <= check["tolerance"]


def test_verify_is_deterministic(tmp_path) -> None:
    first, second = tmp_path / "first.json", tmp_path / "second.json"
    assert main(["verify", *FEW, "--json", str(first), "--jobs", "1"]) == 0
    assert main(["verify", *FEW, "--json", str(second), "--jobs", "2"]) == 0
    assert first.read_bytes() == second.read_bytes()


def test_json_to_standard_output(capsys) -> None:
    assert main(["verify", "1.2", "--json", "-"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)[0]["label"] == "1.2"
    assert "verify: 1 results" in captured.err


def test_a_failing_check_exits_1(monkeypatch, capsys) -> None:
    from morphosym import verification

    real = verification.outcome

    def failing(label: str):
        outcome = real(label)
        report = outcome.verification.reports[0]
        broken = type(report)(report.method, report.parameters, 1.0, report.tolerance, False)
        verification = type(outcome.verification)(label, (broken,))
        return type(outcome)(label, outcome.steps, verification, outcome.agrees, outcome.conclusion)

    monkeypatch.setattr(verification, "outcome", failing)
    assert main(["verify", "1.2", "--jobs", "1"]) == 1
    assert "FAILED" in capsys.readouterr().out


def test_the_mutants_command(capsys) -> None:
    assert main(["verify", "--mutants", "1.31", "1.61", "--jobs", "1"]) == 0
    out = capsys.readouterr().out
    assert "killed" in out.splitlines()[1] and "100.0%" in out and "equivalent" in out
    assert "Plantings in the derivations" in out and "step-identity" in out and "SURVIVED" not in out


def test_unknown_label_exits_2_naming_the_nearest() -> None:
    # a letter no claim will take: the nearest label is the equation itself, whatever gets registered
    result = run("show", "1.21z")
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "1.21z" in result.stderr and "nearest registered labels: 1.21," in result.stderr


def test_eval_and_bad_parameters(capsys) -> None:
    assert main(["eval", "1.21a", "sigma_star=2", "mu=1"]) == 0
    assert float(capsys.readouterr().out) == pytest.approx(1.6180339887498949)
    assert main(["eval", "1.21a", "sigma_star=1e-120", "mu=1e-120"]) == 0  # was nan, exit 0
    assert float(capsys.readouterr().out) == pytest.approx(1.324717957244746, rel=1e-14)
    assert main(["eval", "1.21a", "sigma_star=2", "mu=-1"]) == 2
    err = capsys.readouterr().err
    assert "'mu'" in err and "(0, inf)" in err
    assert main(["eval", "1.21a", "sigma_star=2"]) == 2
    assert "missing parameter 'mu'" in capsys.readouterr().err
    assert main(["eval", "1.21a", "sigma_star=x", "mu=1"]) == 2
    assert main(["eval", "1.1"]) == 2
    assert main(["eval", "1.3c", "t=1e300", "k=1e10", "S0=1"]) == 2
    assert "beyond the range of double precision" in capsys.readouterr().err


def test_eval_of_a_matrix_result(capsys) -> None:
    d = chapter["1.61a"]
    values = {n: (2.0 if n in ("A11", "A22", "A33") else 0.1) for n in d.twin.names}
    values["J_A"] = 1.0
    assert main(["eval", "1.61a", *(f"{n}={v}" for n, v in values.items())]) == 0
    rows = capsys.readouterr().out.strip().splitlines()
    assert len(rows) == 3 and all(len(row.split()) == 3 for row in rows)


@pytest.mark.parametrize("jobs", ["0", "-1", "two", "100000000000"])
def test_jobs_must_be_positive(jobs: str, capsys) -> None:
    assert main(["verify", "1.2", "--jobs", jobs]) == 2
    assert "--jobs" in capsys.readouterr().err


def test_output_paths_are_checked_before_any_work(tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.setattr("morphosym.verification.verify_all", lambda *a, **k: pytest.fail("it verified first"))
    afile = tmp_path / "afile"
    afile.write_text("")
    for args in (
        ["figure", "1.3", "--out", str(afile)],
        ["figure", "1.3", "--out", str(afile / "sub")],
        ["build", "--out", str(afile)],
        ["verify", "--json", str(afile / "x.json")],
        ["verify", "--json", str(tmp_path / "missing" / "x.json")],
        ["verify", "--json", str(tmp_path)],
        # the review's cases: a folder that cannot be made, one root may not write into
        ["build", "--out", "/proc/morphosym-x", "--no-pdf"],
        ["reference", "1.19", "--grid", "t=0:1:3", "--out", "/nonexistent/x.csv"],
        ["reference", "1.19", "--grid", "t=0:1:3", "--out", "/proc/x.csv"],
    ):
        assert main(args) == 2, args
        assert "error:" in capsys.readouterr().err


def test_a_huge_grid_is_refused_before_it_is_built(monkeypatch, capsys) -> None:
    """The product of the axes is checked first: 10^10 points are refused at once, not built."""
    import itertools

    monkeypatch.setattr(itertools, "product", lambda *a: pytest.fail("the grid was built"))
    args = ["reference", "1.19", "--grid", "t=0:1:100000", "--grid", "mu=1:2:100000"]
    assert main(args) == 2
    assert "10000000000 points" in capsys.readouterr().err


def test_a_closed_pipe_ends_quietly(tmp_path) -> None:
    for command in (
        "list --no-check | head -3",
        "show 1.21 | head -1",
        "eval 1.2 sigma=1,2,3 E=1 S0=1 | head -c 5",
    ):
        script = f"set -o pipefail; {sys.executable} -m morphosym {command} >/dev/null; echo $?"
        result = subprocess.run(
            ["bash", "-c", script],
            capture_output=True,
            text=True,
            timeout=120,
            env={"MORPHOSYM_CACHE": str(tmp_path), "PATH": "/usr/bin:/bin"},
        )
        assert "Traceback" not in result.stderr and "BrokenPipe" not in result.stderr, command
        assert result.stdout.strip() == "0", (command, result.stdout, result.stderr)


def test_an_internal_error_is_one_line_and_exits_3(monkeypatch, capsys) -> None:
    monkeypatch.setattr(cli, "cmd_show", lambda args: 1 / 0)
    assert main(["show", "1.2"]) == 3
    err = capsys.readouterr().err
    assert "internal error: ZeroDivisionError" in err and "Traceback" not in err


def test_console_script_is_installed() -> None:
    script = Path(sys.executable).with_name("morphosym")
    result = subprocess.run([str(script), "show", "1.1"], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0 and "Geometric stretch" in result.stdout


def test_figure_writes_png_and_pdf_deterministically(tmp_path) -> None:
    # drawn twice, each time into an empty cache (so drawn, not copied), then a third time from the
    # cache the first drawing filled: the same bytes all three times
    first, second, third = tmp_path / "a", tmp_path / "b", tmp_path / "c"
    for out, cache in (
        (first, tmp_path / "cache-1"),
        (second, tmp_path / "cache-2"),
        (third, tmp_path / "cache-1"),
    ):
        result = run("figure", "1.3", "--out", str(out), cache=cache)
        assert result.returncode == 0, result.stderr
        assert result.stdout.split() == [str(out / "fig-1.3.png"), str(out / "fig-1.3.pdf")]
    kept = sorted(p.name for p in (tmp_path / "cache-1").rglob("fig-*"))
    assert kept == ["fig-1.3.pdf", "fig-1.3.png"]
    for name in ("fig-1.3.png", "fig-1.3.pdf"):
        data = (first / name).read_bytes()
        assert len(data) > 10_000 and data == (second / name).read_bytes() == (third / name).read_bytes()
    assert (first / "fig-1.3.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (first / "fig-1.3.pdf").read_bytes()[:5] == b"%PDF-"


@pytest.mark.parametrize("label", ["1.5", "front-1d"])
def test_every_figure_is_drawn(tmp_path, label: str) -> None:
    assert main(["figure", label, "--out", str(tmp_path)]) == 0
    assert (tmp_path / f"fig-{label}.png").stat().st_size > 10_000
    assert (tmp_path / f"fig-{label}.pdf").stat().st_size > 5_000


def test_unknown_figure_exits_2(capsys) -> None:
    assert main(["figure", "1.4"]) == 2
    assert "1.3, 1.5, front-1d" in capsys.readouterr().err


def test_eval_speaks_the_functions_vocabulary(capsys) -> None:
    from morphosym import tumour

    assert main(["eval", "1.14b", "t=1", "l0=0.2", "a=1", "kappa_u0=1.5"]) == 0
    value = float(capsys.readouterr().out.split()[-1])
    assert value == pytest.approx(tumour.front_1d(1.0, 0.2, 1.0, 1.5), rel=1e-14)


def test_show_prints_mathematics_not_sympy_code(capsys) -> None:
    assert main(["show", "1.21a"]) == 0
    out = capsys.readouterr().out
    assert "satisfies" in out and "Eq(" not in out and "**" not in out and "alpha_star" not in out
