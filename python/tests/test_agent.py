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


# The stepped agent. Each built-in scenario's trace says what the robot observed at
# each step and whether each action happened; an agent fed the same, step by step,
# must intend what the control loop's agent intended.

SCENARIOS = os.path.join(ROOT, "domain", "scenarios")


def replay(trace, agent):
    """Steps `agent` through the observations and outcomes of `trace`; returns the
    agent's intentions."""
    intentions = []
    for step in trace["steps"]:
        assert agent.step == step["step"]
        for fluent, value in step["observed"]:
            agent.observe(fluent, value)
        if step["actor"] == "controller":
            agent.controller(step["action"])
            continue
        intention = agent.next_action()
        intentions.append(intention)
        if intention["finished"]:
            break
        agent.record(step["happened"])
    return intentions


@pytest.mark.parametrize("index", range(6))
def test_a_stepped_agent_intends_what_the_loop_did(index):
    tomllib = pytest.importorskip("tomllib")
    path = os.path.join(ROOT, agent.scenarios()[index])
    if not os.path.exists(path):
        pytest.skip(f"{path} not found")
    with open(path, "rb") as f:
        spec = tomllib.load(f)
    trace = agent.run_builtin(index)
    # Everything the agent is told at step 0 is in the trace's observations of step 0.
    stepped = agent.Agent(domain=spec["domain"], goal=spec["agent"]["goal"],
                          max_len=spec.get("max_len", 8))
    intentions = replay(trace, stepped)
    looped = [s for s in trace["steps"] if s["actor"] == "agent"]
    assert [i["action"] for i in intentions] == [s["action"] for s in looped]
    for i, s in zip(intentions, looped):
        assert (i["step"], i["diagnosis"], i["beliefs"], i["plan"]) == \
            (s["step"], s["diagnosis"], s["beliefs"], s["plan"])
    assert stepped.finished == (trace["outcome"] == "finished")


def test_an_agent_from_a_scenario_file_plans_the_errand():
    path = os.path.join(SCENARIOS, "1-planning.toml")
    if not os.path.exists(path):
        pytest.skip(f"{path} not found")
    a = agent.Agent(scenario=path, incremental=False)
    a.observe("loc(rob1,office)", True)
    a.controller()  # select(my_goal)
    first = a.next_action()
    assert first["action"] == "start(1)" and not first["finished"]
    assert first["plan"] == ["move(rob1,kitchen)", "move(rob1,library)",
                             "pickup(rob1,book1)", "move(rob1,kitchen)"]
    assert "loc(rob1,office)" in first["beliefs"]
    a.record(True)
    assert a.step == 2 and a.next_action()["action"] == "move(rob1,kitchen)"


def test_calls_out_of_order_raise_and_change_nothing():
    a = agent.Agent(goal=["loc(book1,kitchen)"], told=["-locked(library)"])
    with pytest.raises(RuntimeError, match="step 0 is the controller's"):
        a.next_action()
    with pytest.raises(RuntimeError, match="no action was attempted"):
        a.record(True)
    with pytest.raises(RuntimeError, match="not a physical fluent"):
        a.observe("colour(rob1)", True)
    with pytest.raises(RuntimeError, match="controller's actions"):
        a.controller("move(rob1,kitchen)")
    assert a.step == 0 and not a.finished
    with pytest.raises(RuntimeError, match="goal"):
        agent.Agent(goal=["loc(nobody,kitchen)"])
    with pytest.raises(RuntimeError, match="could not be opened"):
        agent.Agent(scenario="no/such/scenario.toml")


def test_the_tutorials_agent_with_a_domain_file(monkeypatch):
    # docs/agent-tutorial.md, "Your program as the world": the delivery domain by path
    # (its sensor model beside it), replayed against `aspire agent run`'s trace.
    delivery = os.path.join(ROOT, "domain", "examples", "delivery")
    if not os.path.isdir(delivery):
        pytest.skip(f"{delivery} not found")
    monkeypatch.chdir(ROOT)
    trace = agent.run(os.path.join(delivery, "1-delivery.toml"))
    stepped = agent.Agent(domain="domain/examples/delivery/delivery.al",
                          goal=["delivered(parcel1)"], told=["at(parcel1,farm)"])
    intentions = replay(trace, stepped)
    assert [i["action"] for i in intentions] == trace["agent_actions"]
    assert stepped.finished and trace["goal_reached"]
