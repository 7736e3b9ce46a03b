"""clingo's ``clingo.ast``: not supported by aspire (importing it says so)."""

raise ImportError("aspire does not support the program AST API (clingo.ast)")
