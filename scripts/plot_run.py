#!/usr/bin/python3
"""Plots of a `stereovp run` or `stereovp contention` folder (docs/plots.md): DIR/plots/*.png,
DIR/plots/index.html and DIR/plots/summary.json (the numbers the plots are drawn from).

Usage: scripts/plot_run.py DIR [--trace FILE]

DIR holds a trace (`--trace FILE.json` or `.json.gz`, the Trace Event Format of
docs/observability.md), the run's stats.json and/or the JSON of `stereovp contention
--find-min-clock --json FILE`. Without --trace every .json / .json.gz in DIR is looked at.
Plots: FIFO occupancy over time per port with its losses, bandwidth per port, the PU's stalls,
the camera/PU/VGA frame timeline; words lost against SRAM clock for a minimum-clock search.
Bad input (no trace or search in DIR, a file that cannot be read) is one `plot_run: error:` line,
exit status 2, nothing written. Uses Debian's python3-matplotlib (scripts/setup.sh installs it).
"""
import argparse
import collections
import glob
import gzip
import html
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

OUTCOME_COLOURS = {"captured": "tab:green", "dropped": "tab:gray", "skipped": "tab:olive", "bad_config": "tab:red"}
ENVELOPE_ABOVE = 20000  # points per track above which occupancy is drawn as a per-pixel min/max band


class InputError(Exception):
    pass


def load_json(path):
    """A .json or .json.gz document; InputError when it cannot be read or parsed."""
    try:
        opener = gzip.open if path.endswith(".gz") else open
        with opener(path, "rt", encoding="utf-8") as f:
            return json.load(f)
    except (OSError, EOFError, UnicodeDecodeError, ValueError) as e:
        raise InputError(f"cannot read '{path}': {e}") from e


class Trace:
    """The events of one trace file, grouped by what is plotted (categories of docs/observability.md)."""

    def __init__(self, doc, path):
        events = doc.get("traceEvents") if isinstance(doc, dict) else None
        if not isinstance(events, list):
            raise InputError(f"'{path}' is not a trace: no traceEvents list")
        self.path = path
        self.other = doc.get("otherData") or {}
        self.threads = {}
        self.bursts = collections.defaultdict(list)  # port -> [(ts, dur, words)]
        self.levels = collections.defaultdict(list)  # fifo -> [(ts, words)]
        self.losses = collections.defaultdict(list)  # fifo -> [(ts, "overflow" | "underflow", lost so far)]
        self.frames = collections.defaultdict(list)  # "camera 0", "pu", "vga" -> [(ts, dur, frame, outcome)]
        self.pu_frames = []  # [(ts, dur, args)]
        self.stalls = []  # [(ts, dur)]
        for e in events:
            if e.get("ph") == "M" and e.get("name") == "thread_name":
                self.threads[(e.get("pid"), e.get("tid"))] = e.get("args", {}).get("name")
        try:
            for e in events:
                self.add(e)
        except (KeyError, TypeError, ValueError) as e:
            raise InputError(f"'{path}': malformed event ({e!r})") from e
        self.start, self.end = self.span(events)

    def add(self, e):
        cat, ph = e.get("cat"), e.get("ph")
        if cat == "burst" and ph == "X":
            port = self.threads.get((e["pid"], e["tid"])) or f"port {e['tid']}"
            self.bursts[port].append((float(e["ts"]), float(e["dur"]), int(e["args"]["words"])))
        elif cat == "fifo" and ph == "C":
            self.levels[e["name"]].append((float(e["ts"]), int(e["args"]["words"])))
        elif cat == "fifo" and ph == "i":
            fifo, _, kind = e["name"].rpartition(" ")
            self.losses[fifo].append((float(e["ts"]), kind, int(e.get("args", {}).get("lost", 0))))
        elif cat in ("camera", "vga") and ph == "X":
            track = (self.threads.get((e["pid"], e.get("tid", 0))) or f"camera {e.get('tid', 0)}") if cat == "camera" else "vga"
            a = e.get("args", {})
            self.frames[track].append((float(e["ts"]), float(e["dur"]), a.get("frame"), a.get("outcome", "captured")))
        elif cat == "pu" and ph == "X":
            self.pu_frames.append((float(e["ts"]), float(e["dur"]), e.get("args", {})))
            self.frames["pu"].append((float(e["ts"]), float(e["dur"]), e.get("args", {}).get("frame"), "captured"))
        elif cat == "pu_stall" and ph == "X":
            self.stalls.append((float(e["ts"]), float(e["dur"])))

    def span(self, events):
        """The window of otherData (t0_us, t1_us; null: open), else the events' first to last time."""
        w = self.other.get("window") if isinstance(self.other.get("window"), dict) else {}
        times = [float(e["ts"]) for e in events if "ts" in e and e.get("ph") != "M"]
        ends = [float(e["ts"]) + float(e.get("dur", 0)) for e in events if "ts" in e and e.get("ph") != "M"]
        start = float(w["t0_us"]) if w.get("t0_us") is not None else min(times, default=0.0)
        end = float(w["t1_us"]) if w.get("t1_us") is not None else max(ends, default=start + 1.0)
        return start, max(end, start + 1e-3)

    def empty(self):
        return not (self.bursts or self.levels or self.frames or self.stalls)


def find_inputs(folder, trace_path):
    """(trace, stats, search): whichever the folder has; InputError when it has neither a trace nor a search."""
    if not os.path.isdir(folder):
        raise InputError(f"'{folder}' is not a directory")
    stats_path = os.path.join(folder, "stats.json")
    stats = load_json(stats_path) if os.path.exists(stats_path) else None
    trace, search = None, None
    if trace_path:
        trace = Trace(load_json(trace_path), trace_path)
    names = sorted(glob.glob(os.path.join(folder, "*.json")) + glob.glob(os.path.join(folder, "*.json.gz")))
    for p in names:
        if os.path.basename(p) in ("stats.json", "config.json") or (trace_path and os.path.samefile(p, trace_path)):
            continue
        doc = load_json(p)
        if isinstance(doc, dict) and "traceEvents" in doc and trace is None:
            trace = Trace(doc, p)
        elif isinstance(doc, dict) and isinstance(doc.get("search"), list) and search is None:
            search = doc
    if trace is None and search is None:
        raise InputError(f"no trace (a .json or .json.gz with traceEvents) and no --find-min-clock JSON in '{folder}'")
    if trace is not None and trace.empty():
        raise InputError(f"'{trace.path}' has no events to plot")
    return trace, stats, search


def to_ms(us):
    return np.asarray(us, dtype=float) / 1000.0


def step_series(points):
    """Times and levels of a counter track in time order (a stable sort: equal times keep file order)."""
    points = sorted(points, key=lambda p: p[0])
    return np.array([p[0] for p in points]), np.array([p[1] for p in points])


def draw_levels(ax, t, v, span):
    if len(t) <= ENVELOPE_ABOVE:
        ax.step(to_ms(t), v, where="post", lw=0.8)
        return
    # One bin per horizontal pixel: the band between the lowest and highest level seen in it.
    edges = np.linspace(span[0], span[1], 1601)
    idx = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, len(edges) - 2)
    hi = np.full(len(edges) - 1, np.nan)
    lo = np.full(len(edges) - 1, np.nan)
    np.fmax.at(hi, idx, v)
    np.fmin.at(lo, idx, v)
    ax.fill_between(to_ms(edges[:-1]), lo, hi, step="post", lw=0.6)


def fifo_depths(stats):
    ports = (stats or {}).get("ports", {})
    return {n: p.get("fifo", {}).get("depth") for n, p in ports.items() if isinstance(p, dict)}


def plot_fifos(trace, stats, path):
    names = sorted(set(trace.levels) | set(trace.losses))
    depths = fifo_depths(stats)
    fig, axes = plt.subplots(len(names), 1, figsize=(11, 1.7 * len(names) + 0.8), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        t, v = step_series(trace.levels.get(name, []))
        if len(t):
            draw_levels(ax, t, v, (trace.start, trace.end))
        depth = depths.get(name)
        if depth:
            ax.axhline(depth, color="0.6", lw=0.6, ls="--")
        top = depth or (v.max() if len(v) else 1)
        for kind, marker, y, colour in (("overflow", "v", top, "tab:red"), ("underflow", "^", 0, "tab:orange")):
            lt = [ts for ts, k, _ in trace.losses.get(name, []) if k == kind]
            if lt:
                ax.plot(to_ms(lt), [y] * len(lt), marker, color=colour, ms=5, label=f"{len(lt)} {kind}s")
        if trace.losses.get(name):
            ax.legend(loc="upper right", fontsize=7)
        ax.set_ylabel(name, rotation=0, ha="right", fontsize=8)
    axes[-1, 0].set_xlabel("simulated time (ms)")
    fig.suptitle("FIFO occupancy (words) per port, losses marked")
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)


def plot_bandwidth(trace, path):
    bins = 200
    edges = np.linspace(trace.start, trace.end, bins + 1)
    width_us = (trace.end - trace.start) / bins
    fig, (ax, bar) = plt.subplots(2, 1, figsize=(11, 7), gridspec_kw={"height_ratios": [3, 2]})
    names = sorted(trace.bursts)
    means = []
    for name in names:
        ts = np.array([b[0] for b in trace.bursts[name]])
        words = np.array([b[2] for b in trace.bursts[name]], dtype=float)
        hist, _ = np.histogram(ts, bins=edges, weights=words * 4.0)
        ax.plot(to_ms(edges[:-1]), hist / width_us, drawstyle="steps-post", lw=0.9, label=name)
        means.append(words.sum() * 4.0 / max(trace.end - trace.start, 1e-9))
    ax.set_xlabel("simulated time (ms)")
    ax.set_ylabel(f"MB/s (bins of {width_us:.0f} µs)")
    ax.legend(fontsize=7, ncol=8, loc="lower center", bbox_to_anchor=(0.5, 1.0), frameon=False)
    fig.suptitle("Bandwidth per controller port (words of its bursts, 4 bytes each)")
    bar.barh(names, means, color="tab:blue")
    bar.set_xlabel("mean MB/s over the trace")
    for y, m in enumerate(means):
        bar.text(m, y, f" {m:.1f}", va="center", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_pu(trace, path):
    fig, (ax, cum) = plt.subplots(2, 1, figsize=(11, 4.5), sharex=True, gridspec_kw={"height_ratios": [1, 2]})
    for ts, dur, a in trace.pu_frames:
        ax.broken_barh([(ts / 1000, dur / 1000)], (0.55, 0.4), color="tab:blue")
        ax.text((ts + dur / 2) / 1000, 0.75, f"frame {a.get('frame')}: {a.get('cycles')} cycles, {a.get('stalls')} stalls",
                ha="center", va="center", fontsize=7, color="white")
    ax.broken_barh([(s / 1000, max(d / 1000, 1e-4)) for s, d in trace.stalls], (0.05, 0.4), color="tab:red")
    ax.set_yticks([0.25, 0.75], ["stalls", "frames"])
    ax.set_ylim(0, 1)
    if trace.stalls:
        st = sorted(trace.stalls)
        total = np.cumsum([d for _, d in st])
        cum.step(to_ms([trace.start] + [s for s, _ in st] + [trace.end]), [0.0, *total, total[-1]], where="post",
                 color="tab:red")
        cum.set_ylim(bottom=0)
    else:
        cum.text(0.5, 0.5, "no stall intervals in the trace", transform=cum.transAxes, ha="center")
    cum.set_ylabel("stalled µs so far")
    cum.set_xlabel("simulated time (ms)")
    cum.set_xlim(trace.start / 1000, trace.end / 1000)
    fig.suptitle("Processing unit: frames and stall intervals")
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)


def plot_frames(trace, path):
    tracks = sorted(t for t in trace.frames if t.startswith("camera")) + [t for t in ("pu", "vga") if t in trace.frames]
    fig, ax = plt.subplots(figsize=(11, 0.7 * len(tracks) + 1.5))
    for y, track in enumerate(reversed(tracks)):
        for ts, dur, frame, outcome in trace.frames[track]:
            ax.broken_barh([(ts / 1000, dur / 1000)], (y + 0.1, 0.8), color=OUTCOME_COLOURS.get(outcome, "tab:purple"),
                           edgecolor="black", lw=0.4)
            if frame is not None:
                ax.text((ts + dur / 2) / 1000, y + 0.5, str(frame), ha="center", va="center", fontsize=7)
    ax.set_yticks([y + 0.5 for y in range(len(tracks))], list(reversed(tracks)))
    ax.set_xlim(trace.start / 1000, trace.end / 1000)
    ax.set_xlabel("simulated time (ms)")
    handles = [matplotlib.patches.Patch(color=c, label=o) for o, c in OUTCOME_COLOURS.items()]
    ax.legend(handles=handles, fontsize=7, ncol=4, loc="upper center", bbox_to_anchor=(0.5, -0.25))
    ax.set_title("Frames: cameras (outcome), processing unit, VGA")
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)


def plot_min_clock(search, path):
    pts = sorted((float(p["mhz"]), int(p["words_lost"])) for p in search["search"])
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", ms=4)
    ax.set_yscale("symlog", linthresh=1)
    m = search.get("min_clock_mhz")
    if m is not None:
        ax.axvline(m, color="tab:green", ls="--", label=f"minimum clean clock {m} MHz")
        ax.legend()
    ax.set_xlabel("SRAM clock (MHz)")
    ax.set_ylabel("words lost")
    ax.set_title("contention --find-min-clock: words lost against SRAM clock")
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)


def summarize(trace):
    """The numbers the plots show, for the index and for checks against stats.json."""
    fifos = {}
    for name in sorted(set(trace.levels) | set(trace.losses)):
        losses = trace.losses.get(name, [])
        lv = [w for _, w in trace.levels.get(name, [])]
        fifos[name] = {"max_words": max(lv) if lv else None,
                       "overflows": sum(1 for _, k, _ in losses if k == "overflow"),
                       "underflows": sum(1 for _, k, _ in losses if k == "underflow"),
                       "first_loss_us": min((t for t, _, _ in losses), default=None)}
    ports = {n: {"bursts": len(b), "words": sum(w for _, _, w in b)} for n, b in sorted(trace.bursts.items())}
    pu = {"frames": len(trace.pu_frames), "cycles": [a.get("cycles") for _, _, a in sorted(trace.pu_frames, key=lambda f: f[0])],
          "stall_intervals": len(trace.stalls), "stalled_us": sum(d for _, d in trace.stalls)}
    return {"trace": os.path.basename(trace.path), "span_us": [trace.start, trace.end], "fifos": fifos, "ports": ports,
            "pu": pu}


def stats_table(stats, summary):
    rows = []
    for name, p in sorted(stats.get("ports", {}).items()):
        f = p.get("fifo", {})
        t = (summary or {}).get("fifos", {}).get(name, {})
        b = (summary or {}).get("ports", {}).get(name, {})
        rows.append(f"<tr><td>{html.escape(name)}</td><td>{p.get('bursts')}</td><td>{b.get('bursts', '')}</td>"
                    f"<td>{p.get('words')}</td><td>{p.get('mb_per_s', 0):.2f}</td><td>{f.get('high_water')}</td>"
                    f"<td>{t.get('max_words', '')}</td><td>{f.get('overflow', {}).get('count')}</td>"
                    f"<td>{f.get('underflow', {}).get('count')}</td></tr>")
    head = ("<tr><th>port</th><th>bursts</th><th>in trace</th><th>words</th><th>MB/s</th><th>high water</th>"
            "<th>max in trace</th><th>overflows</th><th>underflows</th></tr>")
    pu = stats.get("pu", {})
    facts = [("simulated", f"{stats.get('simulated_s', 0) * 1e3:.2f} ms"), ("PU", f"arch {pu.get('arch')}, {pu.get('core')} core, "
             f"{pu.get('frames')} frames, {pu.get('simulated_fps', 0):.2f} fps, {pu.get('stall_cycles')} stall cycles"),
             ("data lost", "yes: " + "; ".join(stats.get("losses", [])) if stats.get("data_lost") else "no")]
    dl = "".join(f"<dt>{html.escape(k)}</dt><dd>{html.escape(str(v))}</dd>" for k, v in facts)
    return f"<h2>Run summary (stats.json)</h2><dl>{dl}</dl><table border=1 cellspacing=0>{head}{''.join(rows)}</table>"


def write_index(out, folder, items, stats, summary, search):
    title = f"stereovp: {html.escape(os.path.basename(os.path.abspath(folder)))}"
    parts = [f"<!doctype html><meta charset=utf-8><title>{title}</title>\n<h1>{title}</h1>\n"]
    if stats:
        parts.append(stats_table(stats, summary) + '\n<p><a href="../stats.json">stats.json</a></p>\n')
    if search:
        parts.append(f"<h2>Minimum SRAM clock</h2><p>{search.get('min_clock_mhz')} MHz "
                     f"({len(search['search'])} runs of the search)</p>\n")
    parts += [f'<figure><img src="{n}"><figcaption>{html.escape(c)}</figcaption></figure>\n' for n, c in items]
    if summary:
        parts.append('<p><a href="summary.json">summary.json</a>: the numbers the plots are drawn from</p>\n')
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write("".join(parts))


def plot_all(folder, trace, stats, search):
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    items, summary = [], None
    if trace is not None:
        summary = summarize(trace)
        with open(os.path.join(out, "summary.json"), "w") as f:
            json.dump(summary, f, indent=2)
        for name, caption, draw, needed in (
                ("fifo_occupancy.png", "FIFO occupancy per port, overflows and underflows", lambda p: plot_fifos(trace, stats, p),
                 trace.levels or trace.losses),
                ("bandwidth.png", "Bandwidth per controller port", lambda p: plot_bandwidth(trace, p), trace.bursts),
                ("pu_stalls.png", "Processing unit frames and stalls", lambda p: plot_pu(trace, p), trace.pu_frames or trace.stalls),
                ("frames.png", "Camera, PU and VGA frames", lambda p: plot_frames(trace, p), trace.frames)):
            if needed:
                draw(os.path.join(out, name))
                items.append((name, caption))
    if search is not None:
        plot_min_clock(search, os.path.join(out, "min_clock.png"))
        items.append(("min_clock.png", "Words lost against SRAM clock (--find-min-clock)"))
    write_index(out, folder, items, stats, summary, search)
    return out, items


def main():
    ap = argparse.ArgumentParser(prog="plot_run.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", help="a run or contention output folder")
    ap.add_argument("--trace", help="the trace file (default: the .json/.json.gz with traceEvents in DIR)")
    a = ap.parse_args()
    try:
        if a.trace and not os.path.isfile(a.trace):
            raise InputError(f"cannot read '{a.trace}': no such file")
        trace, stats, search = find_inputs(a.dir, a.trace)
    except InputError as e:
        print(f"plot_run: error: {e}", file=sys.stderr)
        sys.exit(2)
    out, items = plot_all(a.dir, trace, stats, search)
    print(f"plot_run: {len(items)} plots -> {os.path.join(out, 'index.html')}")


if __name__ == "__main__":
    main()
