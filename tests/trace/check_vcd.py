#!/usr/bin/env python3
"""stereovp run --vcd read back with a third-party VCD reader (vcdvcd) against stats.json.

Per bound port: the rising edges of burst_<port> = ports.<port>.bursts, the maximum of
<port>_level = the FIFO's high_water, the last <port>_overflows = its overflow count; the PU's
busy pulses = pu.frames; a windowed dump holds no change outside its window.
Usage: check_vcd.py STEREOVP_BINARY
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

from vcdvcd import VCDVCD


def value(v):
    return int(v, 2) if all(c in "01" for c in v) else None


def rises(tv):
    return sum(1 for (_, a), (_, b) in zip([(0, "0")] + tv, tv) if value(a) == 0 and value(b) == 1)


def run(binary, d, args):
    r = subprocess.run([binary, "run", "--quiet", "--out", os.path.join(d, "out")] + args,
                       capture_output=True, text=True)
    if r.returncode not in (0, 4):
        sys.exit("stereovp run failed (%d): %s" % (r.returncode, r.stderr))
    with open(os.path.join(d, "out", "stats.json")) as f:
        return json.load(f)


def main():
    binary = sys.argv[1]
    d = tempfile.mkdtemp(prefix="stereovp_trace_vcd_%d_" % os.getpid())
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    try:
        vcd_path = os.path.join(d, "board.vcd")
        stats = run(binary, d, ["--frames", "1", "--set", "clocks.sram_mhz=38", "--vcd", vcd_path])
        vcd = VCDVCD(vcd_path)
        names = set(vcd.signals)
        for port, s in stats["ports"].items():
            if not s["bound"]:
                continue
            burst = vcd["board.memctrl.burst_" + port].tv
            check(rises(burst) == s["bursts"], "%s: %d burst pulses, stats %d" % (port, rises(burst), s["bursts"]))
            level = max(value(v) or 0 for _, v in vcd["board.fifos.%s_level" % port].tv)
            check(level == s["fifo"]["high_water"], "%s: level max %d, high_water %d" % (port, level, s["fifo"]["high_water"]))
            over = value(vcd["board.fifos.%s_overflows" % port].tv[-1][1])
            check(over == s["fifo"]["overflow"]["count"], "%s: %s overflows, stats %d" % (port, over, s["fifo"]["overflow"]["count"]))
        busy = rises(vcd["board.pu.busy"].tv)
        check(busy == stats["pu"]["frames"], "pu busy pulses %d, frames %d" % (busy, stats["pu"]["frames"]))
        for sig in ("board.cameras.left_fval", "board.cameras.right_lval", "board.vga.vsync", "board.memctrl.state"):
            check(sig in names, "no signal " + sig)
        first_loss = next(t for t, v in vcd["board.fifos.camera_left_overflows"].tv if value(v))
        check(abs(first_loss / 1e6 - stats["ports"]["camera_left"]["fifo"]["overflow"]["first_us"]) < 0.006,
              "first camera_left overflow at %d ps" % first_loss)

        win_path = os.path.join(d, "window.vcd")
        run(binary, d, ["--frames", "1", "--vcd", win_path, "--trace-window", "25ms:26ms"])
        win = VCDVCD(win_path)
        for name in win.signals:
            for t, _ in win[name].tv:
                check(25_000_000_000 <= t <= 26_000_000_000, "%s changes at %d ps, outside the window" % (name, t))
    finally:
        shutil.rmtree(d, ignore_errors=True)
    for f in failures[:20]:
        print("FAIL:", f)
    if failures:
        sys.exit(1)
    print("check_vcd: ok")


if __name__ == "__main__":
    main()
