#!/usr/bin/env python3
"""Writes a long-run scenario of the robot domain: a robot that serves a stream of goals.

    python3 benches/allday/make_scenario.py --steps 10000 --goals 500 > allday.toml

The goals are requests (`[[request]]` with `goal`) that arrive every steps/goals steps
from step 0 on (the scenario's `[agent] goal` is the first), each a book in a room,
drawn from a seeded stream, never the goal just before. Two repeating triggered events
interfere at random (seeded by the scenario's `seed`): the library is locked behind the
robot's back, and a book the robot is not holding is moved to another room. Same
arguments, same file.
"""

import argparse
import random

BOOKS = ["book1", "book2"]
ROOMS = ["office", "kitchen", "library"]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=10000)
    p.add_argument("--goals", type=int, default=500)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--chance", type=float, default=0.05)
    a = p.parse_args()
    rng = random.Random(a.seed)
    every = a.steps // a.goals
    goals = []
    last = None
    while len(goals) < a.goals:
        g = f"loc({rng.choice(BOOKS)},{rng.choice(ROOMS)})"
        if g != last:
            goals.append(g)
            last = g
    out = [
        f'name = "A robot that runs all day: {a.goals} goals in {a.steps} steps"',
        'domain = "robot"',
        f"max_steps = {a.steps}",
        f"seed = {a.seed}",
        "",
        "[world]",
        'holds = ["loc(rob1,office)", "loc(book1,library)", "loc(book2,kitchen)"]',
        "",
        "[agent]",
        f'goal = ["{goals[0]}"]',
        'told = ["-locked(library)"]',
        "",
        "[[event]]",
        'when = "-locked(library)"',
        'action = "exo_lock(library)"',
        f"chance = {a.chance}",
        "repeat = true",
        "",
        "[[event]]",
        'when = ["loc(B, R), -in_hand(rob1, B), #room(R2), R2 != R"]',
        'action = "exo_move(B, R2)"',
        f"chance = {a.chance}",
        'pick = "random"',
        "repeat = true",
    ]
    for i, g in enumerate(goals[1:], start=1):
        out += ["", "[[request]]", f"step = {i * every}", f'goal = ["{g}"]']
    print("\n".join(out))


if __name__ == "__main__":
    main()
