"""The shape of the house: public API, docstrings citing the chapter, no derivation code outside."""

from __future__ import annotations

import inspect
import re
from pathlib import Path

import morphosym
from morphosym import chapter, rod

ROOT = Path(__file__).resolve().parents[1]


def test_public_api_is_exported() -> None:
    for name in morphosym.__all__:
        assert hasattr(morphosym, name), name
    for name in rod.__all__:
        assert hasattr(rod, name), name


def test_public_functions_cite_their_equation() -> None:
    for name in rod.__all__:
        if name == "LAWS":
            continue
        function = getattr(rod, name)
        summary = inspect.getdoc(function).splitlines()[0]
        assert re.search(
            r"\(1\.\d+[a-z]?(, 1\.\d+[a-z]?)*\)\.?$|\(1\.\d+[a-z]?\) and \(1\.\d+[a-z]?\)\.?$", summary
        ), summary
        assert "Parameters" in inspect.getdoc(function)
        assert inspect.signature(function).return_annotation is not inspect.Signature.empty


def test_every_builder_docstring_cites_its_label() -> None:
    for label in chapter.labels():
        summary = inspect.getdoc(chapter._entries[label].build).splitlines()[0]
        assert summary.endswith(f"({label})."), (label, summary)


def test_derivations_folder_holds_no_derivation_code() -> None:
    pattern = re.compile(r"dsolve\(|integrate\(|(^|[^.a-z_])solve\(|^def ", re.MULTILINE)
    offenders = [
        p for p in (ROOT / "derivations").rglob("*") if p.is_file() and pattern.search(p.read_text())
    ]
    assert not offenders
