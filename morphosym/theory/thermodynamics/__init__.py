"""The Clausius–Duhem inequality (1.47) and the thermodynamic restrictions of growth laws (§1.3.5):
:mod:`.clausius_duhem` (1.47, the stress-power split 1.55, the sign of 1.64) and :mod:`.coleman_noll`
(the Coleman–Noll procedure 1.52–1.60, with its process model in :mod:`._process`), then
:mod:`.reduced` (the reduced inequality 1.61, the Mandel stress, 1.62–1.64a)."""

from . import clausius_duhem, coleman_noll, reduced  # noqa: F401  (the records register on import)
