"""aspire: an answer set programming system, with clingo's Python API.

A script written for clingo's Python API (5.x) runs with ``import aspire as clingo``
for the common part of the API: ``Control`` (``add``, ``ground``, ``solve`` with
``on_model``/``on_finish``/``yield_``/``assumptions``, externals, ``symbolic_atoms``,
``backend()``, ``configuration``, ``statistics``, ``interrupt``), ``Model``,
``SolveHandle``, ``SolveResult`` and the ``Symbol`` API (``Function``, ``Number``,
``String``, ``Tuple_``, ``Infimum``, ``Supremum``, ``parse_term``, ``SymbolType``).
What aspire does not have (propagators, theory atoms, ``@``-functions calling Python,
``async_`` solving) raises a ``RuntimeError`` that names it.

``aspire.agent`` runs the intentional agent's scenarios, and steps an agent that a
program feeds observations (``aspire.agent.Agent``).
"""

from ._support import MessageCode, ModelType, SymbolType, TruthValue
from ._aspire import (
    Backend,
    Configuration,
    Control,
    Function,
    Infimum,
    Model,
    Number,
    SolveHandle,
    SolveResult,
    String,
    Supremum,
    Symbol,
    SymbolicAtom,
    SymbolicAtoms,
    Tuple_,
    parse_term,
    version,
)

__version__ = "0.1.0"


def clingo_main(*args, **kwargs):
    """clingo's application framework is not supported: run the aspire command line."""
    raise RuntimeError(
        "clingo_main: aspire's Python module has no application framework "
        "(run the aspire command line instead)"
    )


__all__ = [
    "Backend",
    "Configuration",
    "Control",
    "Function",
    "Infimum",
    "MessageCode",
    "Model",
    "ModelType",
    "Number",
    "SolveHandle",
    "SolveResult",
    "String",
    "Supremum",
    "Symbol",
    "SymbolType",
    "SymbolicAtom",
    "SymbolicAtoms",
    "TruthValue",
    "Tuple_",
    "clingo_main",
    "parse_term",
    "version",
]
