"""The shape of the house: public API, docstrings citing the chapter, no derivation code outside."""

from __future__ import annotations

import inspect
import re
from pathlib import Path

import morphosym
from morphosym import chapter, constitutive, figures, growth, rod, tumour

ROOT = Path(__file__).resolve().parents[1]


def test_public_api_is_exported() -> None:
    for name in morphosym.__all__:
        assert hasattr(morphosym, name), name
    for module in (rod, tumour, constitutive, growth):
        for name in module.__all__:
            assert hasattr(module, name), name


def test_public_functions_cite_their_equation() -> None:
    public = [getattr(rod, name) for name in rod.__all__ if name not in ("LAWS", "Homeostasis")]
    public += [growth.material_point]
    public += [getattr(tumour, name) for name in tumour.__all__ if name != "LayeredTumour"]
    public += [getattr(constitutive, name) for name in constitutive.__all__ if name != "ENERGIES"]
    public += [tumour.LayeredTumour.n, tumour.LayeredTumour.l, figures.write_figure]
    for function in public:
        summary = inspect.getdoc(function).splitlines()[0]
        assert re.search(
            r"\((Fig )?1\.\d+[a-z]?(, (Fig )?1\.\d+[a-z]?)*\)\.?$|\(1\.\d+[a-z]?\) and \(1\.\d+[a-z]?\)\.?$"
            r"|\(Fig 1\.\d, (left|right)\)\.$",
            summary,
        ), summary
        assert inspect.signature(function).return_annotation is not inspect.Signature.empty
        if function.__name__ not in ("n", "l"):
            assert "Parameters" in inspect.getdoc(function), function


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
