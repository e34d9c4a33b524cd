"""Moved to :mod:`morphosym.theory.balance`; the old name stays importable."""

import sys

from .theory import balance as _moved

sys.modules[__name__] = _moved
