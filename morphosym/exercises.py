"""Moved to :mod:`morphosym.faces.exercises`; the old name stays importable."""

import sys

from .faces import exercises as _moved

sys.modules[__name__] = _moved
