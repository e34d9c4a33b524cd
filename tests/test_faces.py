"""One record, four faces: the terminal, the PDF's LaTeX, the web book's page and the notebook's
``show()`` are written from one outline, so every part of every record reaches every face."""

from __future__ import annotations

from collections import Counter

import pytest

from morphosym import chapter, teaching
from morphosym.faces import myst, outline, tex, text
from morphosym.faces._prose import prose_latex, prose_markdown
from morphosym.notation import pretty


def _faces(label: str, outcome) -> dict[str, str]:
    d = chapter[label]
    shown = teaching.Shown(d)
    # the notebook's show() with the same measured checks (show(label, checks=True) runs them anew)
    notebook = myst.to_markdown(d, outcome.steps, outcome.verification)
    before_checks = "**Independent checks**"
    assert shown._repr_markdown_().split(before_checks)[0] == notebook.split(before_checks)[0]
    return {
        "text": text.to_text(d, outcome.steps, outcome.verification),
        "latex": tex.to_latex(d, outcome.steps, outcome.verification),
        "web": myst.to_markdown(d, outcome.steps, outcome.verification, page=True),
        "notebook": notebook,
    }


def _expected(part, face: str, d) -> list[str]:
    """What must appear in ``face`` for ``part``."""
    prose = {
        "text": lambda s: s,
        "latex": lambda s: prose_latex(s, d.section, d.label),
        "web": lambda s: prose_markdown(s, d.section, d.label),
        "notebook": lambda s: prose_markdown(s, d.section, d.label),
    }[face]
    error = {
        "text": text.error_text,
        "latex": tex.error_tex,
        "web": myst.error_markdown,
        "notebook": myst.error_markdown,
    }[face]
    math = (lambda r, t: pretty(r)) if face == "text" else (lambda r, t: t)
    pieces = _pieces(part, face, d, prose, error, math)
    return [line for piece in pieces for line in _lines(piece, face)]


def _lines(piece: str, face: str) -> list[str]:
    return [_flat(piece)] if piece else []


def _flat(text_: str) -> str:
    """Whitespace collapsed: the faces indent displays inside lists and wrap prose at their width."""
    return " ".join(text_.split())


def _pieces(part, face: str, d, prose, error, math) -> list[str]:
    match part:
        case outline.Heading(label, title, section, verdict):
            return [label, prose(title), verdict] + ([section] if face != "latex" else [])
        case outline.Assumptions(items):
            return [prose(a) for a in items]
        case outline.ShownStep() as step:
            shown = [math(step.relation, step.tex)]
            if face == "text" and step.boxed:
                shown.append(pretty(step.result))
            return [prose(step.reason), step.status, prose(step.source), *shown]
        case outline.Conclusion(status, _):
            return [status]
        case outline.Printed(kind, relation, tex_, _):
            return [math(relation, tex_)] if kind == "shown" else []
        case outline.Reading(relation, tex_):
            return [math(relation, tex_)]
        case outline.Note(note):
            return [] if face == "text" else [prose(note)]  # the terminal wraps the note's lines
        case outline.Checks(reports, planned):
            return [error(r.max_rel_error) for r in reports] + [prose(m) for m, _ in planned]
        case outline.Figure(name, caption):
            return [name] if face != "text" else [name, caption]
    raise AssertionError(part)


def _missing(label: str, faces: dict[str, str], outcome) -> list[tuple[str, str, str]]:
    """The parts of the record's outline that a face does not show: each piece must appear in the
    face at least as often as the outline holds it (so that a reading whose form is also a step
    of the derivation is still missed when a writer drops it)."""
    d = chapter[label]
    parts = outline.outline(d, outcome.steps, outcome.verification)
    missing = []
    for face, written in faces.items():
        flat = _flat(written)
        wanted = Counter()
        owner = {}
        for part in parts:
            for piece in _expected(part, face, d):
                wanted[piece] += 1
                owner[piece] = type(part).__name__
        missing += [(face, owner[piece], piece[:60]) for piece, n in wanted.items() if flat.count(piece) < n]
    return missing


@pytest.mark.parametrize("label", chapter.labels())
def test_every_part_reaches_every_face(label: str, outcomes) -> None:
    assert _missing(label, _faces(label, outcomes[label]), outcomes[label]) == []


def test_the_ambiguous_reading_and_the_corrected_form_are_on_every_face(outcomes) -> None:
    """The drift this house ended: (1.19)'s reading was in the PDF and the terminal only."""
    d = chapter["1.19"]
    faces = _faces("1.19", outcomes["1.19"])
    reading = next(p for p in outline.outline(d) if isinstance(p, outline.Reading))
    for face in ("latex", "web", "notebook"):
        assert _flat(reading.tex) in _flat(faces[face]), face
        assert "Reading taken" in faces[face], face
    for label in ("1.18b", "1.21"):  # errata: the boxed result is the corrected form, on every face
        e = outline.erratum(chapter[label])
        for face, written in _faces(label, outcomes[label]).items():
            shown = pretty(chapter[label].result) if face == "text" else e.corrected_tex
            assert _flat(shown) in _flat(written), face


def test_a_writer_that_drops_a_part_is_caught(outcomes, monkeypatch) -> None:
    """Mutate the Markdown writer to drop the reading: the face test's comparison finds it missing
    on the web page and in the notebook, though (1.19)'s reading is also one of its steps."""
    real = outline.outline
    monkeypatch.setattr(
        myst, "outline", lambda *a, **k: tuple(p for p in real(*a, **k) if not isinstance(p, outline.Reading))
    )
    missing = _missing("1.19", _faces("1.19", outcomes["1.19"]), outcomes["1.19"])
    assert {(face, part) for face, part, _ in missing} >= {("web", "Reading"), ("notebook", "Reading")}
    assert {face for face, _, _ in missing} == {"web", "notebook"}
