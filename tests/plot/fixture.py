"""A small hand-made trace in the conventions of docs/observability.md, with the stats.json figures
it implies: the plot script's input when no run is wanted (and its expected numbers)."""
import json


def make_fixture(folder, gz=False):
    """Writes DIR/trace.json[.gz] and DIR/stats.json; returns the expected summary figures."""
    ev = [{"ph": "M", "pid": 1, "name": "process_name", "args": {"name": "memory controller"}},
          {"ph": "M", "pid": 2, "name": "process_name", "args": {"name": "fifos"}}]
    ports = ["camera_left", "vga"]
    for tid, name in enumerate(ports):
        ev.append({"ph": "M", "pid": 1, "tid": tid, "name": "thread_name", "args": {"name": name}})
    bursts = {"camera_left": 0, "vga": 0}
    level = {"camera_left": 0, "vga": 20}
    high = dict(level)
    lost = 0
    for k in range(400):
        t = 10.0 * k
        # camera_left fills by 3 words and drains by 2 bursts of... a saw tooth up to 32 and overflows
        level["camera_left"] = (level["camera_left"] + 3) if k % 12 else 0
        if level["camera_left"] > 32:
            level["camera_left"] = 32
            lost += 1
            ev.append({"ph": "i", "s": "t", "pid": 2, "tid": 0, "cat": "fifo", "name": "camera_left overflow",
                       "ts": t + 0.5, "args": {"lost": lost}})
        ev.append({"ph": "C", "pid": 2, "cat": "fifo", "name": "camera_left", "ts": t,
                   "args": {"words": level["camera_left"]}})
        high["camera_left"] = max(high["camera_left"], level["camera_left"])
        if k % 12 == 0:
            ev.append({"ph": "X", "pid": 1, "tid": 0, "cat": "burst", "name": "burst", "ts": t, "dur": 0.64,
                       "args": {"words": 32, "addr": 4 * k, "frame": 0, "late": 0}})
            bursts["camera_left"] += 1
        if k % 5 == 0:
            level["vga"] = 20 + (k % 7)
            high["vga"] = max(high["vga"], level["vga"])
            ev.append({"ph": "C", "pid": 2, "cat": "fifo", "name": "vga", "ts": t + 1, "args": {"words": level["vga"]}})
            ev.append({"ph": "X", "pid": 1, "tid": 1, "cat": "burst", "name": "burst", "ts": t + 1, "dur": 0.2,
                       "args": {"words": 10, "addr": k, "frame": 0, "late": 0}})
            bursts["vga"] += 1
    ev.append({"ph": "i", "s": "t", "pid": 2, "cat": "fifo", "name": "vga underflow", "ts": 2000.0, "args": {"lost": 1}})
    for cam in (0, 1):
        for f, outcome in enumerate(("captured", "dropped", "captured")):
            ev.append({"ph": "X", "pid": 3, "tid": cam, "cat": "camera", "name": "frame", "ts": 1300.0 * f + 5 * cam,
                       "dur": 1200.0, "args": {"frame": f, "outcome": outcome}})
    cycles = [3000, 3007]
    for f, c in enumerate(cycles):
        ev.append({"ph": "X", "pid": 4, "tid": 0, "cat": "pu", "name": "frame", "ts": 200.0 + 1800 * f, "dur": c / 10.0,
                   "args": {"frame": f, "cycles": c, "stalls": c - 3000}})
    for s in range(7):
        ev.append({"ph": "X", "pid": 4, "tid": 1, "cat": "pu_stall", "name": "stall", "ts": 2100.0 + 10 * s, "dur": 0.1})
    ev.append({"ph": "X", "pid": 5, "tid": 0, "cat": "vga", "name": "frame", "ts": 0.0, "dur": 1668.0, "args": {"frame": 0}})
    doc = {"traceEvents": ev, "displayTimeUnit": "ns", "otherData": {"version": "fixture"}}
    name = "trace.json.gz" if gz else "trace.json"
    if gz:
        import gzip
        with gzip.open(f"{folder}/{name}", "wt") as f:
            json.dump(doc, f)
    else:
        with open(f"{folder}/{name}", "w") as f:
            json.dump(doc, f)
    stats = {"simulated_s": 0.004, "data_lost": True, "losses": ["camera_left: overflow"],
             "pu": {"arch": 5, "core": "model", "frames": 2, "per_frame": [{"cycles": c} for c in cycles]},
             "ports": {p: {"bursts": bursts[p], "words": bursts[p] * (32 if p == "camera_left" else 10), "mb_per_s": 1.0,
                           "fifo": {"depth": 32, "high_water": high[p],
                                    "overflow": {"count": lost if p == "camera_left" else 0},
                                    "underflow": {"count": 1 if p == "vga" else 0}}} for p in ports}}
    with open(f"{folder}/stats.json", "w") as f:
        json.dump(stats, f)
    return stats
