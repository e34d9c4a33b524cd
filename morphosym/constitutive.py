"""Moved to :mod:`morphosym.theory.constitutive`; the old name stays importable."""

import sys

from .theory import constitutive as _moved

sys.modules[__name__] = _moved
