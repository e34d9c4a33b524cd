"""Moved to :mod:`morphosym.theory.growth`; the old names (``morphosym.growth`` and its modules) stay
importable, as the same modules."""

import sys

from .theory import growth as _moved
from .theory.growth import _common, _point, cauchy, eshelby, general, taber  # noqa: F401

sys.modules[__name__] = _moved
for _name in ("_common", "_point", "cauchy", "eshelby", "general", "taber"):
    sys.modules[f"{__name__}.{_name}"] = sys.modules[f"{_moved.__name__}.{_name}"]
