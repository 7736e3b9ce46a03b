"""clingo's ``clingo.core`` names, from aspire."""

from ._support import MessageCode, OrderedEnum, TruthValue

__all__ = ["MessageCode", "OrderedEnum", "TruthValue"]
