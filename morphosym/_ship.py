"""``python -m morphosym._ship``: write the registry's shipped summary again (``_registry.json``), which
the first ``morphosym list`` of a fresh install reads; run it after any change to the package's source
(a test fails while the summary is stale). A door of the house, beside the command: it builds every
record through the command's own summary rows."""

from ._cache import SHIPPED, source_key, write_shipped
from .cli import unverified_summary

if __name__ == "__main__":
    write_shipped(unverified_summary())
    print(f"wrote {SHIPPED} for source {source_key()}")
