"""clingo's ``clingo.theory_atoms``: not supported by aspire (importing it says so)."""

raise ImportError("aspire does not support theory atoms (clingo.theory_atoms)")
