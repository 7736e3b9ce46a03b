"""clingo's ``clingo.solving`` names, from aspire."""

from ._aspire import Model, SolveHandle, SolveResult
from ._support import ModelType

__all__ = ["Model", "ModelType", "SolveHandle", "SolveResult"]
