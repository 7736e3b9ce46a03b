"""clingo's ``clingo.application``: not supported by aspire (importing it says so)."""

raise ImportError("aspire does not support the application framework (clingo.application; run the aspire command line instead)")
