"""Moved to :mod:`morphosym.faces.style`; the old name stays importable."""

import sys

from .faces import style as _moved

sys.modules[__name__] = _moved
