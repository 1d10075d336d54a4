#!/usr/bin/python3
"""Plots of a `stereovp sweep` folder (docs/sweeps.md): DIR/plots/*.png and DIR/plots/index.html.

Usage: scripts/sweep_plot.py DIR

The plots are the spec's "plots" list (DIR/spec.json):
  {"kind": "lines", "x": KEY, "y": METRIC, "series": KEY}   a metric over one key, a line per value
                                                             of another (e.g. minimum clock over FIFO
                                                             depth per policy)
  {"kind": "heatmap", "x": KEY, "y": KEY, "value": METRIC}  a metric over two keys
with "reduce": "max" (default), "min" or "mean" over points that share the plotted coordinates,
"where": {KEY: VALUE, ...} to plot only the points with those values, and an optional "title". Without a list: each metric over the first swept key (a line per value of the
second), and a heat map when the first two keys are grid keys. Points without a value (failed, or
no clean clock found) are left out; a boolean metric plots as 0/1.
Uses Debian's python3-matplotlib (scripts/setup.sh installs it).
"""
import csv
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REDUCE = {"max": max, "min": min, "mean": lambda v: sum(v) / len(v)}


def number(text):
    if text in ("true", "false"):
        return 1.0 if text == "true" else 0.0
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def axis_values(rows, key):
    """Sorted distinct values of a key: numbers when all are numbers, else text in first-seen order."""
    seen = list(dict.fromkeys(r[key] for r in rows))
    if all(number(v) is not None for v in seen):
        return sorted(seen, key=number), True
    return seen, False


def default_plots(spec):
    keys = list(spec.get("grid", {})) + list(spec.get("random", {}).get("keys", {}))
    grid = list(spec.get("grid", {}))
    plots = []
    for m in spec["metrics"]:
        p = {"kind": "lines", "x": keys[0], "y": m}
        if len(keys) > 1:
            p["series"] = keys[1]
        plots.append(p)
        if len(grid) > 1:
            plots.append({"kind": "heatmap", "x": grid[0], "y": grid[1], "value": m})
    return plots


def grouped(rows, coords, metric, reduce):
    cells = {}
    for r in rows:
        v = number(r[metric])
        if v is not None:
            cells.setdefault(tuple(r[c] for c in coords), []).append(v)
    return {k: REDUCE[reduce](v) for k, v in cells.items()}


def plot_lines(rows, p, path, random_keys):
    x, y, series = p["x"], p["y"], p.get("series")
    # Random samples of x are points of a cloud, not a curve: markers only.
    style = {"linestyle": "none"} if x in random_keys else {}
    cells = grouped(rows, [x] + ([series] if series else []), y, p.get("reduce", "max"))
    xs, numeric = axis_values(rows, x)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for s in (axis_values(rows, series)[0] if series else [None]):
        pts = [(xv, cells[(xv, s) if series else (xv,)]) for xv in xs if ((xv, s) if series else (xv,)) in cells]
        if not pts:
            continue
        px = [number(a) if numeric else xs.index(a) for a, _ in pts]
        ax.plot(px, [b for _, b in pts], marker="o", markersize=3 if len(pts) > 30 else 5,
                label=f"{series} = {s}" if series else None, **style)
    if not numeric:
        ax.set_xticks(range(len(xs)), xs)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.grid(True, alpha=0.3)
    if series:
        ax.legend(fontsize=8)
    ax.set_title(p.get("title", f"{y} over {x}" + (f" per {series}" if series else "")))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_heatmap(rows, p, path, random_keys):
    x, y, value = p["x"], p["y"], p["value"]
    cells = grouped(rows, [x, y], value, p.get("reduce", "max"))
    xs, ys = axis_values(rows, x)[0], axis_values(rows, y)[0]
    grid = [[cells.get((xv, yv), float("nan")) for xv in xs] for yv in ys]
    fig, ax = plt.subplots(figsize=(max(5, 0.6 * len(xs) + 2), max(3.5, 0.45 * len(ys) + 1.5)))
    im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
    ax.set_xticks(range(len(xs)), xs, rotation=45 if len(xs) > 8 else 0)
    ax.set_yticks(range(len(ys)), ys)
    if len(xs) * len(ys) <= 120:
        for j, row in enumerate(grid):
            for i, v in enumerate(row):
                if not math.isnan(v):
                    ax.text(i, j, f"{v:.0f}" if v == int(v) else f"{v:.3g}", ha="center", va="center", fontsize=7, color="w")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    fig.colorbar(im, ax=ax, label=value)
    ax.set_title(p.get("title", f"{value} over {x} x {y}"))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: sweep_plot.py DIR")
    out = sys.argv[1]
    try:
        spec = json.load(open(os.path.join(out, "spec.json")))
        rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
    except OSError as e:
        print(f"sweep_plot: error: {e}", file=sys.stderr)
        sys.exit(2)
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    items = []
    random_keys = set(spec.get("random", {}).get("keys", {}))
    for n, p in enumerate(spec.get("plots") or default_plots(spec)):
        name = f"plot_{n:02d}_{p['kind']}.png"
        where = {k: v if isinstance(v, str) else json.dumps(v) for k, v in p.get("where", {}).items()}
        subset = [r for r in rows if all(number(r[k]) == number(v) if number(v) is not None else r[k] == v
                                         for k, v in where.items())]
        (plot_lines if p["kind"] == "lines" else plot_heatmap)(subset, p, os.path.join(out, "plots", name), random_keys)
        items.append((name, p))
    title = html.escape(spec.get("description", f"stereovp sweep: {spec['command']}"))
    body = "".join(f'<figure><img src="{n}"><figcaption>{html.escape(json.dumps(p))}</figcaption></figure>\n'
                   for n, p in items)
    with open(os.path.join(out, "plots", "index.html"), "w") as f:
        f.write(f"<!doctype html><meta charset=utf-8><title>{title}</title>\n<h1>{title}</h1>\n"
                f"<p>{len(rows)} points, <a href=\"../results.csv\">results.csv</a>, "
                f"<a href=\"../spec.json\">spec.json</a></p>\n{body}")
    print(f"sweep_plot: {len(items)} plots -> {os.path.join(out, 'plots', 'index.html')}")


if __name__ == "__main__":
    main()
