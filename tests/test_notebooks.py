"""The teaching notebooks execute from their text form (jupytext + nbclient); a failing cell fails."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "derivations").glob("*.py"))

pytestmark = pytest.mark.xdist_group("notebooks")


def test_one_notebook_per_part_of_the_chapter() -> None:
    assert len(NOTEBOOKS) == 5
    for path in NOTEBOOKS:
        text = path.read_text()
        assert text.startswith("# ---\n# jupyter:") and "# %% [markdown]" in text
        assert "check_answer(" in text, f"{path.name} has no checked exercise"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_executes(path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    jupytext = pytest.importorskip("jupytext")
    nbclient = pytest.importorskip("nbclient")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.setenv("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    notebook = jupytext.read(path)
    client = nbclient.NotebookClient(
        notebook, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
    )
    client.execute()
    outputs = [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    rendered = [
        o for o in outputs if "text/markdown" in o.get("data", {}) or "image/png" in o.get("data", {})
    ]
    assert rendered, "a notebook shows at least one record or figure"
    assert os.environ.get("MPLBACKEND") == "Agg"
