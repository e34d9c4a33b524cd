"""The package's version, on the ground floor: the faces print it, the package re-exports it."""

__version__ = "0.1.0"
