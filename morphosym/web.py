"""Moved to :mod:`morphosym.faces.web`; the old name stays importable."""

import sys

from .faces import web as _moved

sys.modules[__name__] = _moved
