"""The teaching notebooks execute from their text form (jupytext + nbclient) under the kernel's
default (inline) backend: each plotting cell shows its own image once, every notebook is a lesson
with at least four graded exercises, and running all of it reveals no answer."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import sympy as sp

from morphosym import exercises
from morphosym.notation import latex

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "derivations").glob("*.py"))

pytestmark = pytest.mark.xdist_group("notebooks")


def _exercise_keys(text: str) -> list[str]:
    return sorted(set(re.findall(r'check\("(\d\d\.\d)"', text)))


def test_one_lesson_per_part_of_the_chapter_one_on_the_errata_and_one_on_the_tube() -> None:
    assert len(NOTEBOOKS) == 7
    for path in NOTEBOOKS:
        text = path.read_text()
        assert text.startswith("# ---\n# jupyter:") and "# %% [markdown]" in text
        assert "**The question.**" in text and "show(" in text and "slider(" in text, path.name
        keys = _exercise_keys(text)
        assert len(keys) >= 4, f"{path.name} has {len(keys)} graded exercises"
        kinds = {exercises.exercise(key).kind for key in keys}
        assert kinds == {"derivation", "numeric", "erratum"}, (path.name, kinds)
        levels = [exercises.exercise(key).level for key in keys]
        assert levels[0] < levels[-1], f"{path.name}: difficulty does not rise"
        for key in keys:
            assert f'solution("{key}")' in text and f'exercise("{key}")' in text


@pytest.mark.parametrize("key", list(exercises.EXERCISES))
def test_every_exercise_accepts_its_answer_and_refuses_a_wrong_one(key: str) -> None:
    e = exercises.exercise(key)
    expected = e.expected()
    if e.kind == "erratum":
        right, wrong = sorted(expected), sorted(expected | {"1.1"})
    elif e.kind == "derivation":
        right, wrong = sp.expand(expected), expected + sp.Rational(1, 7) * next(iter(expected.free_symbols))
    else:
        right, wrong = float(expected) * (1 + 1e-9), float(expected) * 1.01 + 0.01
    assert exercises.check(key, right).endswith("correct.")
    verdict = exercises.check(key, wrong)
    assert "not yet" in verdict and e.hint in verdict
    assert "not answered yet" in exercises.check(key, None)
    with pytest.raises(ValueError, match="unknown exercise"):
        exercises.check("99.9", 1.0)


def test_a_derivation_answer_is_never_evaluated_from_text() -> None:
    with pytest.raises(TypeError, match="never evaluated"):
        exercises.check("01.1", "__import__('os').system('echo hacked')")


def _visible(cell: dict) -> str:
    """What a reader sees of a cell's outputs, with the folded solutions taken out."""
    out = []
    for output in cell.get("outputs", []):
        if output.get("output_type") == "stream":
            out.append(output.get("text", ""))
        data = output.get("data", {})
        if "text/html" in data:
            out.append(re.sub(r"<details>.*?</details>", "", data["text/html"], flags=re.S))
        elif "text/markdown" in data:
            out.append(re.sub(r"<details>.*?</details>", "", data["text/markdown"], flags=re.S))
        elif "text/plain" in data and "image/png" not in data:
            out.append(data["text/plain"])
    return "\n".join(out)


def _revealing(expected: object) -> list[str]:
    if isinstance(expected, sp.Basic):
        return [latex(expected), str(expected)]
    value = float(expected)  # type: ignore[arg-type]
    short = f"{value:.6g}"
    return [f"{value:.6f}", f"{value:.5f}", f"{value:.4f}"] + ([short] if len(short) >= 4 else [])


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs_under_its_default_backend(path: Path, tmp_path: Path, monkeypatch) -> None:
    jupytext = pytest.importorskip("jupytext")
    nbclient = pytest.importorskip("nbclient")
    monkeypatch.delenv("MPLBACKEND", raising=False)  # the kernel's own default: inline
    monkeypatch.setenv("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    notebook = jupytext.read(path)
    client = nbclient.NotebookClient(
        notebook, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
    )
    client.execute()
    code = [cell for cell in notebook.cells if cell.cell_type == "code"]
    errors = [o for cell in code for o in cell.get("outputs", []) if o.get("output_type") == "error"]
    assert not errors, errors
    # each plotting cell shows its own figure, exactly once
    for cell in code:
        images = [o for o in cell.get("outputs", []) if "image/png" in o.get("data", {})]
        plots = re.match(r"^(plot_\w+|figures\.figure_\w+)\(", cell.source.strip())
        if plots:
            assert len(images) == 1, f"{path.name}: {cell.source!r} shows {len(images)} images"
        elif "slider(" not in cell.source:
            assert not images, f"{path.name}: {cell.source!r} shows a figure it did not draw"
    # Run All reveals no answer: no expected value outside the folded solutions, checks say so
    visible = "\n".join(_visible(cell) for cell in code)
    text = path.read_text()
    for key in _exercise_keys(text):
        e = exercises.exercise(key)
        expected = e.expected()
        assert f"Exercise {key}: not answered yet" in visible
        if e.kind == "erratum":
            shown = set(re.findall(r'show\("([0-9a-z.]+)"', text))
            assert not (shown & set(expected)), f"{path.name} shows the errata exercise {key} asks for"
        else:
            for form in _revealing(expected):
                assert form not in visible, f"{path.name}: the answer of {key} ({form}) is visible"
    folded = [cell for cell in code if cell.source.startswith("solution(")]
    shown = [o["data"]["text/markdown"] for cell in folded for o in cell.outputs if "data" in o]
    assert shown and all(markdown.startswith("<details>") for markdown in shown)


def test_try_to_fool_names_the_stage_that_caught_each_mutant() -> None:
    """A definition has no check, yet its mutants do not survive: the conclusion and the printed form
    catch them (the review saw every mutant of (1.1) reported 'survived')."""
    from morphosym import teaching

    table = teaching.try_to_fool("1.1")
    assert table.rows and all(status == "killed" for _, _, status, _ in table.rows)
    assert all("conclusion" in by and "printed form" in by for _, _, _, by in table.rows)
    checked = teaching.try_to_fool("1.19")
    assert any("checks (" in by for _, _, _, by in checked.rows)
    assert "| caught by |" in checked._repr_markdown_()
    # the planted derivations (issue 21): each caught by the steps or the conclusion, stage named
    planted = [row for row in checked.rows if row[0].startswith("planted: ")]
    assert {row[0] for row in planted} >= {"planted: step-identity", "planted: premise-only"}
    assert all(status == "killed" and ("steps" in by or "conclusion" in by) for _, _, status, by in planted)


@pytest.mark.parametrize("bad", [None, 3, 1.2])
def test_show_and_try_to_fool_refuse_a_label_that_is_not_one(bad) -> None:
    from morphosym import teaching

    for function in (teaching.show, teaching.try_to_fool):
        with pytest.raises(KeyError, match="a label is a string"):
            function(bad)


DERIVATIONS = [key for key, e in exercises.EXERCISES.items() if e.kind == "derivation"]


@pytest.mark.parametrize("key", DERIVATIONS)
def test_the_grader_refuses_answers_right_only_on_part_of_the_range(key: str) -> None:
    """The review's wrong answers: a Heaviside switching on at 3, a Piecewise switching at 1e4 (both
    outside the old draws from [0.3, 2]), and |x| or sqrt(x²) for a real x of unknown sign."""
    expected = exercises.exercise(key).expected()
    assert exercises._same_expression(expected, expected)
    assert exercises._same_expression(sp.expand(expected), expected)
    symbols = sorted(expected.free_symbols, key=str)
    for x in symbols:
        assert not exercises._same_expression(expected + sp.Heaviside(x - 3), expected), x
        switched = sp.Piecewise((expected, x < 10**4), (2 * expected, True))
        assert not exercises._same_expression(switched, expected), x
        if not x.is_nonnegative:  # a real of unknown sign: |x| is not x
            for disguise in (sp.Abs(x), sp.sqrt(x**2)):
                assert not exercises._same_expression(expected.subs(x, disguise), expected), (x, disguise)
