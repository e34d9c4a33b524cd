"""The table of contents of the chapter: its parts and sections, the modules that register their
records, the web book's pages, the API reference and where each figure is drawn.

Read by the registry (which modules to import), the PDF, the web book, the CLI and the tests, so that a
new section is declared here, once: add a :class:`Part` (or a heading to an existing one), and the
records, the document, the web page and the API reference follow.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "API_MODULES",
    "FIGURE_AFTER",
    "FULL_WIDTH",
    "PARTS",
    "RECORD_MODULES",
    "SECTIONS",
    "Part",
    "figures_after",
    "part_of",
]


@dataclass(frozen=True)
class Part:
    """A part of the chapter (a numbered section and its subsections): one page of the web book.

    Attributes
    ----------
    number, title
        The section number (``"1.2"``) and its heading.
    sections
        The subsections' headings, by number.
    modules
        The modules whose records make up the part (imported on the registry's first use).
    page, page_title
        The web book's page (its file name without ``.md``) and the page's title.
    api
        The public modules of the part, documented in the API reference.
    """

    number: str
    title: str
    sections: dict[str, str]
    modules: tuple[str, ...]
    page: str
    page_title: str
    api: tuple[str, ...] = ()


PARTS: tuple[Part, ...] = (
    Part(
        "1.2",
        "Growing rods",
        {
            "1.2.1": "Elastic rods",
            "1.2.2": "Pure growth and tip growth",
            "1.2.3": "Tumour growth driven by nutrient diffusion",
            "1.2.4": "Rods between walls and homeostasis",
            "1.2.5": "A tumour between walls: growth coupled to stress",
        },
        ("morphosym.rod", "morphosym.tumour"),
        "growing-rods",
        "Growing rods (§1.2)",
        ("morphosym.rod", "morphosym.tumour"),
    ),
    Part(
        "1.3",
        "The three-dimensional theory",
        {
            "1.3.1": "Kinematics: F = AG",
            "1.3.2": "Mass and the balance laws",
            "1.3.3": "Constitutive laws",
            "1.3.4": "Growth laws",
            "1.3.5": "Thermodynamic restrictions of growth laws",
        },
        ("morphosym.theory",),
        "three-dimensional-theory",
        "The three-dimensional theory (§1.3)",
        ("morphosym.theory.constitutive", "morphosym.theory.growth"),
    ),
    Part(
        "1.4",
        "The growing cylindrical tube (morphosym's addition: the chapter's conclusion names it, "
        "its text lacks it)",
        {
            "1.4.1": "Residual stress in a grown bilayer",
            "1.4.2": "The opening-angle experiment",
            "1.4.3": "Stability: Euler buckling of the tube",
            "1.4.4": "Stability: mucosal folding, the circumferential wrinkling of a growing tube",
        },
        ("morphosym.tube",),
        "growing-tube",
        "The growing tube (§1.4, morphosym's addition)",
        ("morphosym.tube", "morphosym.tube.buckling", "morphosym.tube.wrinkling", "morphosym.tube.stroh"),
    ),
)

#: every section's heading, parts and subsections, by number
SECTIONS: dict[str, str] = {
    number: heading
    for part in PARTS
    for number, heading in ((part.number, part.title), *part.sections.items())
}

#: the modules whose records make up the chapter, imported on the registry's first use
RECORD_MODULES: tuple[str, ...] = tuple(module for part in PARTS for module in part.modules)

#: the API reference: the package, each part's public modules, then the faces and the FE benchmarks
API_MODULES: tuple[str, ...] = (
    "morphosym",
    *(module for part in PARTS for module in part.api),
    "morphosym.teaching",
    "morphosym.exercises",
    "morphosym.figures",
    "morphosym.style",
    "morphosym.fe",
    "morphosym.verification",
    "morphosym.document",
)

#: a figure drawn after the record that completes it: (name, caption), or a tuple of them
FIGURE_AFTER: dict[str, tuple[str, str] | tuple[tuple[str, str], ...]] = {
    "1.14b": (
        "front-1d",
        "The 1D tumour front across the phase switch: closed forms (lines), independent numerics",
    ),
    "1.16d": (
        "1.3",
        "Fig 1.3: the nutrient in spheres smaller than, equal to and larger than the critical radius",
    ),
    "1.32": ("1.5", "Fig 1.5: stress and size of the layered tumour between walls"),
    "T.3": ("tube-hoop", "The residual hoop stress across the wall of two grown bilayer tubes"),
    "T.7": ("tube-opening", "The opening angle of the cut ring against the hoop growth of one layer"),
    "T.8": (
        "tube-buckling",
        "The exact critical strain of the growth-free tube approaches Euler's as (B/L) squared",
    ),
    "T.9": (
        (
            "tube-growth-buckling",
            "Growth alters buckling: the grown tube's critical strain, from its natural length, against "
            "Euler's strain for its grown shape (equal moduli, where T.9's strain is T.8's); hoop growth "
            "of the inner layer (tension outside) lowers it, "
            "hoop growth of the outer layer (tension inside) raises it",
        ),
    ),
    "T.11": (
        (
            "tube-folding",
            "Mucosal folding of a growing tube held at its outer face: the critical growth of each mode n, "
            "for three thicknesses of the mucosa (equal moduli, isotropic growth); the pattern n_cr is the "
            "minimum, and the thinner mucosa folds into more wrinkles",
        ),
        (
            "tube-folding-phases",
            "The pattern of folds n_cr against the mucosa's thickness, for three modulus ratios of mucosa "
            "to outer layer (A = 1, B = 2, isotropic growth; n_cr by descent to the least g_cr(n) from "
            "the film's estimate): the thinner and the softer the mucosa, the more folds, until the outer "
            "layer is itself thin (at H = 1.5 the equal-moduli tube has more folds than at H = 1.25); "
            "with its outer face free, a thick mucosa grows without folding for g up to 8",
        ),
    ),
}

#: the figures drawn at full width (two or three panels); the others are one column wide
FULL_WIDTH = frozenset({"1.3", "1.5", "tube-folding-phases", "tube-folded"})


def figures_after(label: str) -> list[tuple[str, str]]:
    """The figures drawn after the result ``label``: (name, caption) pairs, for the PDF and the web."""
    spec = FIGURE_AFTER.get(label)
    if spec is None:
        return []
    return [spec] if isinstance(spec[0], str) else list(spec)  # type: ignore[list-item]


def part_of(section: str) -> Part | None:
    """The part that holds ``section`` (``"1.2.4"`` → the part 1.2), or None."""
    top = ".".join(section.split(".")[:2])
    return next((part for part in PARTS if part.number == top), None)
