"""The intentional agent: run a scenario of the AIA control loop and get its trace, or
step an agent that your program feeds observations and asks for the next action.

Scenario runs
-------------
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

A stepped agent (a robot's control node)
----------------------------------------
``Agent(domain="robot", goal=[...], told=[...], max_len=8, sensors=None,
incremental=True)`` is an agent whose world is yours: ``domain`` is ``"robot"`` or the
path of an AL file, ``goal`` the fluent literals ``my_goal`` stands for, ``told`` what
the agent knows at step 0 besides what it observes. ``Agent(scenario=path)`` takes
domain, goal and plan length from a scenario file instead (its world is ignored). At
each step, ``observe(fluent, value)`` records what the robot senses; then either the
controller acts (``controller("select(my_goal)")``, which step 0 must do, or
``controller("abandon(my_goal)")``) or the agent does::

    agent = Agent(goal=["loc(book1,kitchen)"], told=["-locked(library)"])
    for fluent, value in robot.sense():
        agent.observe(fluent, value)
    agent.controller("select(my_goal)")           # step 0: the goal is selected
    while True:
        for fluent, value in robot.sense():
            agent.observe(fluent, value)
        intention = agent.next_action()           # reasons; the action is attempted
        if intention["finished"]:
            break
        agent.record(robot.do(intention["action"]))   # whether it happened

``next_action()`` returns ``{"step", "action", "finished", "diagnosis", "beliefs",
"plan", "note", "seconds"}`` (``diagnosis`` the exogenous actions the agent assumes to
explain what it observed, ``plan`` the new activity's plan when the action is
``start(N)``); ``step`` and ``finished`` are properties. A call out of order (an action
recorded before one is intended, a step without the controller or the agent acting) or
a fluent or action the domain does not have raises ``RuntimeError`` and leaves the
agent as it was.
"""

from ._aspire import Agent
from ._aspire import agent_run as run
from ._aspire import agent_run_builtin as run_builtin
from ._aspire import agent_run_text as run_text
from ._aspire import agent_scenarios as scenarios

__all__ = ["Agent", "run", "run_builtin", "run_text", "scenarios"]
