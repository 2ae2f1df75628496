"""The package version, in one place (records carry it)."""

__version__ = "0.2.0"
