"""The six built-in agent scenarios driven from Python against the command line, from
one run of each measurement.

    python3 python/tools/agent_vs_cli.py --cli target/release/aspire [--runs N]

Per scenario, in interleaved rounds, the median over N runs of:
- `aspire agent run FILE`: the CLI process's wall clock (start-up included);
- `aspire.agent.run(FILE)`: the same run in-process from Python (the simulated world
  and the trace as dictionaries);
- a stepped `aspire.agent.Agent` fed the observations and outcomes of that trace (a
  control node's calls: `observe`, `controller`, `next_action`, `record`), which
  reasons exactly as the run did but simulates no world;
and the number of reasoning steps. Run from the repository's root. A measurement, not a
test: nothing here asserts a time.
"""

import argparse
import os
import statistics
import subprocess
import time
import tomllib

import aspire.agent as agent


def stepped(trace, spec):
    a = agent.Agent(domain=spec["domain"], goal=spec["agent"]["goal"],
                    max_len=spec.get("max_len", 8))
    for step in trace["steps"]:
        for fluent, value in step["observed"]:
            a.observe(fluent, value)
        if step["actor"] == "controller":
            a.controller(step["action"])
            continue
        if a.next_action()["finished"]:
            break
        a.record(step["happened"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default="target/release/aspire")
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args()
    files = agent.scenarios()
    times = {f: {"cli": [], "run": [], "stepped": []} for f in files}
    steps = {}
    for _ in range(args.runs):
        for f in files:
            with open(f, "rb") as h:
                spec = tomllib.load(h)
            start = time.perf_counter()
            subprocess.run([args.cli, "agent", "run", f], check=True,
                           stdout=subprocess.DEVNULL)
            times[f]["cli"].append(time.perf_counter() - start)
            start = time.perf_counter()
            trace = agent.run(f)
            times[f]["run"].append(time.perf_counter() - start)
            start = time.perf_counter()
            stepped(trace, spec)
            times[f]["stepped"].append(time.perf_counter() - start)
            steps[f] = sum(1 for s in trace["steps"] if s["actor"] == "agent")
    print("| scenario | agent steps | `aspire agent run`, ms | `aspire.agent.run`, ms "
          "| stepped `Agent`, ms |")
    print("|---|---:|---:|---:|---:|")
    for i, f in enumerate(files, 1):
        m = {k: statistics.median(v) * 1e3 for k, v in times[f].items()}
        print(f"| {i} | {steps[f]} | {m['cli']:.1f} | {m['run']:.1f} | {m['stepped']:.1f} |")
    print(f"load average at the end: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
