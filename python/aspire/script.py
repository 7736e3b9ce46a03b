"""clingo's ``clingo.script``: not supported by aspire (importing it says so)."""

raise ImportError("aspire does not support embedded scripts (clingo.script)")
