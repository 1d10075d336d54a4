#!/usr/bin/python3
"""The plot of a `stereovp faults` campaign folder (docs/faults.md): DIR/campaign.png, one bar per
fault type stacked by outcome class (masked, detected, sdc), from DIR/summary.csv.

Usage: scripts/faults_plot.py DIR
Uses Debian's python3-matplotlib (scripts/setup.sh installs it).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CLASSES = [("masked", "#9bbb59"), ("detected", "#4f81bd"), ("sdc", "#c0504d")]


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: faults_plot.py DIR")
    folder = sys.argv[1]
    path = os.path.join(folder, "summary.csv")
    if not os.path.exists(path):
        sys.exit(f"faults_plot.py: error: {path} does not exist (not a campaign folder)")
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if int(r["total"]) > 0]
    if not rows:
        sys.exit(f"faults_plot.py: error: {path} lists no faults")
    types = [r["type"] for r in rows]
    fig, ax = plt.subplots(figsize=(max(6.0, 0.9 * len(types) + 2), 4.5))
    bottom = [0] * len(rows)
    for name, colour in CLASSES:
        values = [int(r[name]) for r in rows]
        ax.bar(types, values, bottom=bottom, label=name, color=colour)
        bottom = [b + v for b, v in zip(bottom, values)]
    total = sum(int(r["total"]) for r in rows)
    ax.set_ylabel("faults")
    ax.set_title(f"Fault campaign: outcome per fault type ({total} runs)")
    ax.legend()
    plt.setp(ax.get_xticklabels(), rotation=30, ha="right")
    fig.tight_layout()
    out = os.path.join(folder, "campaign.png")
    fig.savefig(out, dpi=100)
    print(out)


if __name__ == "__main__":
    main()
