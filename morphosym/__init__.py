"""morphosym: the chapter on morphoelasticity as verified, executable mathematics.

``morphosym.chapter`` is the registry of the chapter's results, in chapter order; each entry is a
:class:`Derivation` (built on first use) with its steps, its verdict against the printed form and
its independent numeric checks.
"""

from __future__ import annotations

import importlib
from typing import Any

from . import symbols
from ._checks import Check, CheckReport, Residual, Slack, Verification
from ._derivation import (
    VERDICTS,
    Chapter,
    Derivation,
    Step,
    StepCheck,
    UnknownLabelError,
    chapter,
)
from ._numeric import Constraint, Parameter, Twin
from ._version import __version__
from .faces.tex import to_latex
from .faces.text import to_text
from .notation import latex, pretty

#: submodules imported on first use (``morphosym.rod``, ``from morphosym import tumour``): the records
#: are derived lazily, so that ``import morphosym`` costs little more than ``import sympy``
_LAZY = frozenset(
    {"balance", "coleman_noll", "constitutive", "document", "figures", "growth", "kinematics", "rod"}
    | {"teaching", "thermodynamics", "tumour", "cli", "verification", "contents", "faces", "tube", "fe"}
    | {"exercises", "web", "style", "notation"}
)


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "VERDICTS",
    "Chapter",
    "Check",
    "CheckReport",
    "Constraint",
    "Derivation",
    "Parameter",
    "Residual",
    "Slack",
    "Step",
    "StepCheck",
    "Twin",
    "UnknownLabelError",
    "Verification",
    "__version__",
    "balance",
    "chapter",
    "coleman_noll",
    "constitutive",
    "growth",
    "kinematics",
    "latex",
    "pretty",
    "rod",
    "symbols",
    "thermodynamics",
    "to_latex",
    "to_text",
    "tumour",
]
