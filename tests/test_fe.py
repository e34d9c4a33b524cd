"""The FE benchmarks on felupe (coarse meshes) and the reference export for other FE codes."""

from __future__ import annotations

import csv
import json
import sys

import numpy as np
import pytest

from morphosym import chapter, rod
from morphosym.cli import main

felupe = pytest.importorskip("felupe")

from morphosym import fe  # noqa: E402  (after the skip: the module needs felupe)


def test_walls_benchmark_matches_the_closed_form_and_converges_as_one_over_k() -> None:
    closed = rod.walls_stress(0.5, "neo-hookean", 1.0)
    errors = [abs(fe._walls_stress(1.5, 1.0, bulk, cells=(3, 2, 2)) / closed - 1) for bulk in (1e3, 1e4)]
    assert errors[1] < 1e-5
    assert 8.0 < errors[0] / errors[1] < 12.0  # first order in 1/K, as the convergence study says


def test_free_uniform_growth_leaves_no_stress_in_felupe() -> None:
    assert fe._free_stress(1.3, 1.0, 1e4) < 1e-9


def test_homeostasis_at_the_quadrature_points_reaches_the_closed_form() -> None:
    closed = float(chapter["1.50a"].twin(**{"lambda": 1.0}, sigma_star=-0.3, mu=1.0))
    assert fe._homeostasis(-0.3, 1.0, 1e4) == pytest.approx(closed, rel=5e-5)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"mu": 0.0}, "mu must be a positive"),
        ({"bulk": 10.0}, "bulk must be at least 100 mu"),
        ({"growth": np.diag([1.0, 0.0, 1.0])}, "growth must have positive entries"),
        ({"growth": np.eye(2)}, "growth must be a finite 3×3"),
    ],
)
def test_bad_fe_input_names_its_parameter(kwargs, message) -> None:
    arguments = {"mu": 1.0, "bulk": 1e4, "growth": np.eye(3)} | kwargs
    with pytest.raises(ValueError, match=message):
        fe.growth_material(**arguments)


def test_an_empty_mesh_is_refused() -> None:
    with pytest.raises(ValueError, match="cells must be integers >= 2"):
        fe._walls_stress(1.2, 1.0, 1e4, cells=(1, 2, 2))


def test_the_fe_command_prints_the_table(capsys) -> None:
    assert main(["fe", "walls-neo-hookean"]) == 0
    out = capsys.readouterr().out
    assert "walls-neo-hookean" in out and "(1.19)" in out and "in 1/K" in out
    assert main(["fe", "no-such-benchmark"]) == 2


def test_without_felupe_the_fe_command_says_which_extra(monkeypatch, capsys) -> None:
    monkeypatch.setitem(sys.modules, "felupe", None)  # import felupe now fails
    assert main(["fe"]) == 2
    assert 'pip install -e ".[fe]"' in capsys.readouterr().err


def test_reference_csv_reads_back_as_the_twin(tmp_path) -> None:
    out = tmp_path / "ref.csv"
    assert main(["reference", "1.19", "--grid", "t=0:2:21", "--format", "csv", "--out", str(out)]) == 0
    lines = out.read_text().splitlines()
    header = {
        line.split(":", 1)[0][2:]: json.loads(line.split(":", 1)[1])
        for line in lines
        if line.startswith("# ")
    }
    assert header["label"] == "1.19" and header["checks"][0]["passed"] and header["morphosym"]
    rows = list(csv.DictReader(line for line in lines if not line.startswith("#")))
    assert len(rows) == 21
    t = np.array([float(r["t"]) for r in rows])
    values = np.array([float(r["value"]) for r in rows])
    assert np.array_equal(values, chapter["1.19"].twin(t=t, mu=1.0))


def test_reference_json_and_list(tmp_path, capsys) -> None:
    out = tmp_path / "ref.json"
    assert (
        main(["reference", "1.21a", "--grid", "sigma_star=-2:2:5", "--grid", "mu=2", "--out", str(out)]) == 0
    )
    data = json.loads(out.read_text())
    assert [row["mu"] for row in data["values"]] == [2.0] * 5 and data["equation"]
    assert main(["reference", "--list"]) == 0
    listed = capsys.readouterr().out
    assert "1.19" in listed and "FE benchmarks" in listed
    assert main(["reference", "1.19", "--grid", "t=0:2"]) == 2
