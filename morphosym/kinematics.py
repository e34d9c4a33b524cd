"""Moved to :mod:`morphosym.theory.kinematics`; the old name stays importable."""

import sys

from .theory import kinematics as _moved

sys.modules[__name__] = _moved
