"""clingo's ``clingo.propagator``: not supported by aspire (importing it says so)."""

raise ImportError("aspire does not support custom propagators (clingo.propagator)")
