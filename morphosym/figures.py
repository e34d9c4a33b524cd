"""Moved to :mod:`morphosym.faces.figures`; the old name stays importable."""

import sys

from .faces import figures as _moved

sys.modules[__name__] = _moved
