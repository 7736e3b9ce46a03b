"""clingo's ``clingo.control`` names, from aspire."""

from ._aspire import Control

__all__ = ["Control"]
