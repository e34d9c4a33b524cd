"""Moved to :mod:`morphosym.faces.teaching`; the old name stays importable."""

import sys

from .faces import teaching as _moved

sys.modules[__name__] = _moved
