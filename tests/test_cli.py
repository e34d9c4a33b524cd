"""The command line: list, show, verify (with JSON), eval, figure, and its exit statuses."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from morphosym import chapter
from morphosym.cli import main


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "morphosym", *args], capture_output=True, text=True, timeout=300
    )


def test_list_has_a_row_per_result(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    rows = out.splitlines()[2:]
    assert [row.split()[0] for row in rows] == list(chapter.labels())
    assert "erratum" in out and "ambiguous" in out and "definition" in out
    assert "passed" in out and "FAILED" not in out


def test_show_text_and_latex(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["show", "1.21"]) == 0
    text = capsys.readouterr().out
    assert "(1.21)" in text and "erratum" in text and "Steps" in text and "[symbolic" in text
    assert main(["show", "1.21a", "--latex"]) == 0
    tex = capsys.readouterr().out
    assert "\\tag{1.21a}" in tex and "\\boxed{" in tex and "\\alpha^{*}" in tex


def test_show_with_checks(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["show", "1.5b", "--check"]) == 0
    out = capsys.readouterr().out
    assert "passed" in out and "order" in out


def test_verify_writes_json(tmp_path) -> None:
    target = tmp_path / "verification.json"
    result = run("verify", "--json", str(target))
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.strip().splitlines()[-1].startswith("verify: ")
    records = json.loads(target.read_text())
    assert [r["label"] for r in records] == list(chapter.labels())
    for record in records:
        assert set(record) >= {"label", "title", "verdict", "checks"}
        for check in record["checks"]:
            assert set(check) >= {"method", "max_rel_error", "tolerance", "passed"}
            assert check["passed"] and check["max_rel_error"] <= check["tolerance"]


def test_unknown_label_exits_2_naming_the_nearest() -> None:
    # a letter no claim will take: the nearest label is the equation itself, whatever gets registered
    result = run("show", "1.21z")
    assert result.returncode == 2
    assert "1.21z" in result.stderr and "nearest registered labels: 1.21," in result.stderr


def test_eval_and_bad_parameters(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["eval", "1.21a", "sigma_star=2", "mu=1"]) == 0
    assert float(capsys.readouterr().out) == pytest.approx(1.6180339887498949)
    assert main(["eval", "1.21a", "sigma_star=2", "mu=-1"]) == 2
    err = capsys.readouterr().err
    assert "'mu'" in err and "(0, inf)" in err
    assert main(["eval", "1.21a", "sigma_star=2"]) == 2
    assert "missing parameter 'mu'" in capsys.readouterr().err
    assert main(["eval", "1.21a", "sigma_star=x", "mu=1"]) == 2
    assert main(["eval", "1.1"]) == 2


def test_console_script_is_installed() -> None:
    script = Path(sys.executable).with_name("morphosym")
    result = subprocess.run([str(script), "show", "1.1"], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0 and "Geometric stretch" in result.stdout


def test_verify_is_deterministic(tmp_path, capsys: pytest.CaptureFixture[str]) -> None:
    first, second = tmp_path / "first.json", tmp_path / "second.json"
    assert main(["verify", "--json", str(first)]) == 0
    table = capsys.readouterr().out
    assert main(["verify", "--json", str(second)]) == 0
    assert capsys.readouterr().out == table
    assert first.read_bytes() == second.read_bytes()


def test_figure_writes_png_and_pdf_deterministically(tmp_path) -> None:
    first, second = tmp_path / "a", tmp_path / "b"
    for out in (first, second):
        result = run("figure", "1.3", "--out", str(out))
        assert result.returncode == 0, result.stderr
        assert result.stdout.split() == [str(out / "fig-1.3.png"), str(out / "fig-1.3.pdf")]
    for name in ("fig-1.3.png", "fig-1.3.pdf"):
        data = (first / name).read_bytes()
        assert len(data) > 10_000 and data == (second / name).read_bytes()
    assert (first / "fig-1.3.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (first / "fig-1.3.pdf").read_bytes()[:5] == b"%PDF-"


@pytest.mark.parametrize("label", ["1.5", "front-1d"])
def test_every_figure_is_drawn(tmp_path, label: str) -> None:
    result = run("figure", label, "--out", str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert (tmp_path / f"fig-{label}.png").stat().st_size > 10_000
    assert (tmp_path / f"fig-{label}.pdf").stat().st_size > 5_000


def test_unknown_figure_exits_2() -> None:
    result = run("figure", "1.4")
    assert result.returncode == 2 and "1.3, 1.5, front-1d" in result.stderr
