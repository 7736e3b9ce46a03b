"""aspire.agent: scenario runs of the intentional agent, with the trace as Python data.
The expected actions are those of the seed's scenarios (the agent crate's own tests
check the same runs from Rust)."""

import os

import pytest

agent = pytest.importorskip("aspire.agent")

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def test_builtin_scenarios_are_named():
    names = agent.scenarios()
    assert len(names) == 6 and names[0].endswith("1-planning.toml")


def test_planning_scenario_trace():
    t = agent.run_builtin(0)
    assert t["outcome"] == "finished" and t["goal_reached"]
    assert t["agent_actions"] == ["start(1)", "move(rob1,kitchen)", "move(rob1,library)",
                                  "pickup(rob1,book1)", "move(rob1,kitchen)", "finish"]
    start = next(s for s in t["steps"] if s["action"] == "start(1)")
    assert start["actor"] == "agent" and start["happened"]
    assert start["plan"] == t["agent_actions"][1:5]
    assert ("loc(rob1,office)", True) in start["observed"]


def test_a_file_runs_as_the_builtin_does_and_one_shot_agrees():
    path = os.path.join(ROOT, "domain", "scenarios", "5-failure-diagnosis.toml")
    if not os.path.exists(path):
        pytest.skip(f"{path} not found")
    from_file = agent.run(path)
    assert from_file["agent_actions"] == agent.run_builtin(4)["agent_actions"]
    one_shot = agent.run(path, incremental=False)
    assert (one_shot["outcome"], one_shot["goal_reached"]) == ("finished", True)
    assert any(s["diagnosis"] for s in from_file["steps"])


def test_bad_scenarios_raise_with_the_message():
    with pytest.raises(RuntimeError, match="bad.toml:1:"):
        agent.run_text("this is not a scenario [", name="bad.toml")
    with pytest.raises(RuntimeError, match="could not be opened"):
        agent.run("no/such/scenario.toml")
    with pytest.raises(IndexError):
        agent.run_builtin(6)
