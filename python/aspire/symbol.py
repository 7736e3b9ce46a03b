"""clingo's ``clingo.symbol`` names, from aspire."""

from ._aspire import Function, Infimum, Number, String, Supremum, Symbol, Tuple_, parse_term
from ._support import SymbolType

__all__ = ["Function", "Infimum", "Number", "String", "Supremum", "Symbol", "SymbolType", "Tuple_", "parse_term"]
