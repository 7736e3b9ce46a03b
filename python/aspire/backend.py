"""clingo's ``clingo.backend`` names, from aspire."""

from ._aspire import Backend

__all__ = ["Backend"]
