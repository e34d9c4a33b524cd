"""Moved to :mod:`morphosym.faces.document`; the old name stays importable."""

import sys

from .faces import document as _moved

sys.modules[__name__] = _moved
