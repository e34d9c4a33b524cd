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
        summary = inspect.getdoc(chapter.builder(label)).splitlines()[0]
        assert summary.endswith(f"({label})."), (label, summary)


def test_derivations_folder_holds_no_derivation_code() -> None:
    pattern = re.compile(r"dsolve\(|integrate\(|(^|[^.a-z_])solve\(|^def ", re.MULTILINE)
    offenders = [
        p for p in (ROOT / "derivations").rglob("*") if p.is_file() and pattern.search(p.read_text())
    ]
    assert not offenders


# ----------------------------------------------------------------------------- the floors of the house
#: lowest first; a module imports only from its own floor or the floors below (ARCHITECTURE.md)
FLOORS = (
    ("symbols", "notation", "contents", "_version", "_numeric", "_progress", "_cache", "_threads"),  # ground
    ("_checks", "_steps", "_chain", "_derivation"),  # the record and its checks
    ("rod", "tumour", "theory", "tube"),  # the chapter's records, a package per part
    ("verification", "_mutation", "_planted", "fe", "export"),  # verifying; FE benchmarks; generated code
    ("faces",),  # the faces: the outline and its writers, PDF, web, figures, notebooks
    ("cli", "__main__", "_ship", ""),  # the doors: the command, the package's own names
)
#: the old names kept importable (aliases of moved modules): the top floor, that nothing inside imports
_ALIASES = ("document", "web", "teaching", "exercises", "figures", "style")
_ALIASES += ("kinematics", "balance", "constitutive", "thermodynamics", "coleman_noll", "growth")


def _import_graph() -> dict[str, set[str]]:
    """Every module of the package and the package modules it imports, at any depth of its code
    (imports inside functions and under TYPE_CHECKING count: they are arrows all the same)."""
    import ast

    modules = {}
    for path in (ROOT / "morphosym").rglob("*.py"):
        parts = list(path.relative_to(ROOT).with_suffix("").parts)
        package = parts[-1] == "__init__"
        modules[".".join(parts[:-1] if package else parts)] = (path, package)
    graph: dict[str, set[str]] = {}
    for name, (path, package) in modules.items():
        targets = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = name.split(".") if package else name.split(".")[:-1]
                    base = base[: len(base) - (node.level - 1)]
                    target = ".".join(base + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                for alias in node.names:
                    candidate = f"{target}.{alias.name}"
                    targets.add(candidate if candidate in modules else target)
            elif isinstance(node, ast.Import):
                targets |= {alias.name for alias in node.names}
        graph[name] = {t for t in targets if t in modules and t != name}
    return graph


def _floor(module: str) -> int:
    unit = module.split(".")[1] if "." in module else ""
    if unit in _ALIASES:
        return len(FLOORS)
    for level, names in enumerate(FLOORS):
        if unit in names:
            return level
    raise AssertionError(f"{module} is on no floor: add its folder to FLOORS (and ARCHITECTURE.md)")


def test_no_import_circle_and_no_arrow_back_up() -> None:
    graph = _import_graph()
    upward = [
        f"{module} -> {target}"
        for module, targets in graph.items()
        for target in targets
        if _floor(target) > _floor(module)
    ]
    assert upward == []
    # no circle between the units of the house (a floor's folders and modules) nor between modules
    for key in (lambda m: m, lambda m: ".".join(m.split(".")[:2])):
        edges: dict[str, set[str]] = {}
        for module, targets in graph.items():
            edges.setdefault(key(module), set()).update(key(t) for t in targets if key(t) != key(module))
        seen: dict[str, int] = {}

        def visit(node: str, path: tuple[str, ...], edges=edges, seen=seen) -> None:
            seen[node] = 1
            for nxt in sorted(edges.get(node, ())):
                assert seen.get(nxt) != 1, "import circle: " + " -> ".join((*path, nxt))
                if nxt not in seen:
                    visit(nxt, (*path, nxt))
            seen[node] = 2

        for node in sorted(edges):
            if node not in seen:
                visit(node, (node,))


def test_the_floor_test_sees_an_arrow_back_up() -> None:
    """A check of the check: the record machinery importing a face is an arrow back up."""
    assert _floor("morphosym._derivation") < _floor("morphosym.faces.outline")
    assert _floor("morphosym.tube.layers") < _floor("morphosym.verification")


def test_every_expression_is_compiled_by_the_one_wrapper() -> None:
    # _numeric.lambdified is the one place that compiles SymPy (common subexpressions, a Piecewise
    # outside numpy evaluated lazily): no module calls sympy's lambdify around it
    package = Path(morphosym.__file__).parent
    calls = [
        f"{path.relative_to(package)}:{number}"
        for path in sorted(package.rglob("*.py"))
        if path.name != "_numeric.py"
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1)
        if re.search(r"\b(sp|sympy)\.lambdify\(|^\s*from sympy import .*\blambdify\b", line)
    ]
    assert calls == []
