"""clingo's ``clingo.configuration`` names, from aspire."""

from ._aspire import Configuration

__all__ = ["Configuration"]
