"""clingo's ``clingo.symbolic_atoms`` names, from aspire."""

from ._aspire import SymbolicAtom, SymbolicAtoms

__all__ = ["SymbolicAtom", "SymbolicAtoms"]
