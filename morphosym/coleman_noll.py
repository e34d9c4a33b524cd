"""Moved to :mod:`morphosym.theory.thermodynamics.coleman_noll`; the old name stays importable."""

import sys

from .theory.thermodynamics import coleman_noll as _moved

sys.modules[__name__] = _moved
