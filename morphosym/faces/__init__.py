"""The faces of the registry: what a reader sees of a record, in the terminal, the PDF, the web book and
the notebooks, all written from one outline (:mod:`.outline`) by a thin writer per format.

- :mod:`.outline`: a record's parts, in order; :mod:`.text`, :mod:`.tex`, :mod:`.myst`: the writers;
- :mod:`._typeset`, :mod:`._prose`: how relations and prose are typeset (one form per symbol);
- :mod:`.document` (the PDF, ``morphosym build``), :mod:`.web` (the web book), :mod:`.figures`,
  :mod:`.style` (the figures' house style), :mod:`.teaching` and :mod:`.exercises` (the notebooks).

The old module names (``morphosym.document``, ``morphosym.teaching`` …) stay importable.
"""
