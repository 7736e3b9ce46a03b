#!/usr/bin/env python3
"""Draws a long run's latency over time and its memory curve, as one SVG.

    aspire agent run --stats --trace allday.toml > run.txt
    python3 benches/allday/plot.py run.txt > allday.svg

It reads the text trace of `aspire agent run --stats`: each `step N` line, the `stats`
line of a reasoning step (its latency is wait + ground + solve) and the `memory` line of
every step (the resident set). The upper panel is each reasoning step's latency (dots)
and the median of each window of 250 of them (a line); the lower panel the resident set
after each step. It prints the figures the table in docs/PERFORMANCE.md gives on
standard error. Python's standard library only.
"""

import re
import statistics
import sys

STEP = re.compile(r"^step (\d+)\s")
STATS = re.compile(r"stats\s+wait ([\d.]+) ms, ground ([\d.]+) ms, solve ([\d.]+) ms")
MEMORY = re.compile(r"memory\s+rss ([\d.]+) MB, peak ([\d.]+) MB")


def read(path):
    latency, memory = [], []
    step = 0
    with open(path) as f:
        for line in f:
            m = STEP.match(line)
            if m:
                step = int(m.group(1))
                continue
            m = STATS.search(line)
            if m:
                latency.append((step, sum(float(x) for x in m.groups())))
                continue
            m = MEMORY.search(line)
            if m:
                memory.append((step, float(m.group(1)), float(m.group(2))))
    return latency, memory


def panel(x0, y0, w, h, xs_max, ys_max, title, unit):
    """The frame, ticks and labels of a panel; returns a function from data to pixels."""
    out = [
        f'<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#444"/>',
        f'<text x="{x0}" y="{y0 - 8}" font-size="13">{title}</text>',
    ]
    for i in range(6):
        v = ys_max * i / 5
        y = y0 + h - h * i / 5
        out.append(f'<line x1="{x0 - 4}" y1="{y:.1f}" x2="{x0}" y2="{y:.1f}" stroke="#444"/>')
        out.append(
            f'<text x="{x0 - 6}" y="{y + 4:.1f}" font-size="10" text-anchor="end">{v:.1f}</text>'
        )
    for i in range(6):
        v = xs_max * i / 5
        x = x0 + w * i / 5
        out.append(f'<line x1="{x:.1f}" y1="{y0 + h}" x2="{x:.1f}" y2="{y0 + h + 4}" stroke="#444"/>')
        out.append(
            f'<text x="{x:.1f}" y="{y0 + h + 16}" font-size="10" text-anchor="middle">{v:.0f}</text>'
        )
    out.append(
        f'<text x="{x0 - 44}" y="{y0 + h / 2}" font-size="11" transform="rotate(-90 {x0 - 44} {y0 + h / 2})" text-anchor="middle">{unit}</text>'
    )

    def at(x, y):
        return (x0 + w * x / xs_max, y0 + h - h * min(y, ys_max) / ys_max)

    return out, at


def main():
    latency, memory = read(sys.argv[1])
    if not latency:
        sys.exit("no `stats` lines: run `aspire agent run --stats --trace`")
    last_step = max(s for s, _ in latency)
    values = [v for _, v in latency]
    n = len(values)
    k = min(1000, n)
    first, last = statistics.median(values[:k]), statistics.median(values[-k:])
    cap = statistics.quantiles(values, n=100)[98] * 1.5
    w, h = 860, 220
    svg = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{w + 100}" height="{2 * h + 150}" font-family="sans-serif">',
        '<rect width="100%" height="100%" fill="white"/>',
    ]
    frame, at = panel(70, 30, w, h, last_step, cap, "latency of each reasoning step (ms); line: median of 250", "ms")
    svg += frame
    for s, v in latency:
        x, y = at(s, v)
        svg.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="1" fill="#6a9fd8" fill-opacity="0.5"/>')
    points = []
    for i in range(0, n - 249, 125):
        window = latency[i : i + 250]
        x, y = at(window[len(window) // 2][0], statistics.median(v for _, v in window))
        points.append(f"{x:.1f},{y:.1f}")
    svg.append(f'<polyline points="{" ".join(points)}" fill="none" stroke="#c0392b" stroke-width="2"/>')
    if memory:
        top = max(p for _, _, p in memory) * 1.1
        frame, at = panel(70, h + 100, w, h, last_step, top, "resident memory after each step (MB; the largest of each bucket of steps)", "MB")
        svg += frame
        # The largest resident set of each bucket of steps, so that no peak is lost.
        size = max(1, len(memory) // 1000)
        pts = [
            at(memory[i][0], max(r for _, r, _ in memory[i : i + size]))
            for i in range(0, len(memory), size)
        ]
        svg.append(
            '<polyline points="'
            + " ".join(f"{x:.1f},{y:.1f}" for x, y in pts)
            + '" fill="none" stroke="#27ae60" stroke-width="1.5"/>'
        )
    svg.append("</svg>")
    print("\n".join(svg))
    peak = max((p for _, _, p in memory), default=float("nan"))
    print(
        f"{n} reasoning steps over {last_step} steps; median latency {first:.2f} ms (first {k}), "
        f"{last:.2f} ms (last {k}), ratio {last / first:.2f}; slowest {max(values):.2f} ms; "
        f"peak RSS {peak:.1f} MB",
        file=sys.stderr,
    )


if __name__ == "__main__":
    main()
