"""Moved to :mod:`morphosym.theory.thermodynamics.clausius_duhem`; the old name stays importable."""

import sys

from .theory.thermodynamics import clausius_duhem as _moved

sys.modules[__name__] = _moved
