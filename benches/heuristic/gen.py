#!/usr/bin/env python3
"""Writes a random blocks world instance for blocks.lp (deterministic in its seed).

    python3 benches/heuristic/gen.py N HORIZON SEED > instance.lp

Initial and goal states are random sets of towers over N blocks.
"""

import random
import sys


def towers(blocks, rnd):
    rnd.shuffle(blocks)
    on, stacks = {}, []
    for b in blocks:
        if stacks and rnd.random() < 0.7:
            s = rnd.choice(stacks)
            on[b] = s[-1]
            s.append(b)
        else:
            on[b] = "table"
            stacks.append([b])
    return on


def main():
    n, h, seed = (int(a) for a in sys.argv[1:4])
    rnd = random.Random(seed)
    bs = [f"b{i}" for i in range(1, n + 1)]
    init, goal = towers(list(bs), rnd), towers(list(bs), rnd)
    print(f"% blocks world: {n} blocks, seed {seed}, horizon {h} (benches/heuristic/gen.py)")
    print(f"#const t = {h}.")
    print("block(" + ";".join(bs) + ").")
    for b, l in sorted(init.items()):
        print(f"init(on({b},{l})).")
    for b, l in sorted(goal.items()):
        print(f"goal(on({b},{l})).")


if __name__ == "__main__":
    main()
