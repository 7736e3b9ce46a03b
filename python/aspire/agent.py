"""The intentional agent: run a scenario of the AIA control loop and get its trace.

``run(path)`` runs a scenario file (its domain files are read relative to its
directory), ``run_text(text, name=..., directory=...)`` a scenario given as text, and
``run_builtin(i)`` one of the six scenarios of the seed (``scenarios()`` names them).
Each returns the trace as a dictionary::

    {"name": ..., "outcome": "finished" | "out_of_steps" | "stopped",
     "goal_reached": bool, "final_state": [fluent, ...], "agent_actions": [...],
     "steps": [{"step": int, "actor": "agent" | "controller", "action": str,
                "happened": bool, "observed": [(fluent, bool), ...],
                "diagnosis": [(action, step), ...], "beliefs": [...], "plan": [...],
                "events": [...], "note": str | None}, ...]}

``incremental=False`` reasons one-shot (the whole program grounded at every step).
A scenario that does not load raises ``RuntimeError`` with the messages; a run that
stopped on an error raises ``RuntimeError`` whose ``trace`` attribute holds the steps
played before it.
"""

from ._aspire import agent_run as run
from ._aspire import agent_run_builtin as run_builtin
from ._aspire import agent_run_text as run_text
from ._aspire import agent_scenarios as scenarios

__all__ = ["run", "run_builtin", "run_text", "scenarios"]
