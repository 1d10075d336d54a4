"""--vcd-rtl (docs/rtl.md, "RTL waveform"): the Verilated PU's VCD, read back with a small reader of
the standard format, against the run's own results; the window; the results unchanged by dumping.

Usage: test_vcd_rtl.py STEREOVP_BINARY [unittest options]
"""
import filecmp
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

BIN = sys.argv[1]
PU_PERIOD_PS = 100000  # pu_mhz 10


def scratch(name):
    d = os.path.join(tempfile.gettempdir(), f"stereovp_vcd_rtl_{os.getpid()}_{name}")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def stereovp(*args):
    return subprocess.run([BIN, *args], capture_output=True, text=True)


def read_vcd(path):
    """(timescale, {full name: [(time, int value)]}) of a VCD file; x/z bits read as 0."""
    names, changes, scope, timescale, t = {}, {}, [], None, 0
    with open(path) as f:
        tokens = iter(f.read().split())
    for tok in tokens:
        if tok == "$timescale":
            timescale = "".join(iter(lambda: next(tokens), "$end"))
        elif tok in ("$version", "$date", "$comment"):
            for _ in iter(lambda: next(tokens), "$end"):
                pass
        elif tok == "$scope":
            next(tokens)
            scope.append(next(tokens))
        elif tok == "$upscope":
            scope.pop()
        elif tok == "$var":
            _, _, code, name = next(tokens), next(tokens), next(tokens), next(tokens)
            names.setdefault(code, []).append(".".join(scope + [name]))
        elif tok.startswith("#"):
            t = int(tok[1:])
        elif tok[0] in "bB":
            code = next(tokens)
            changes.setdefault(code, []).append((t, int(tok[1:].replace("x", "0").replace("z", "0"), 2)))
        elif tok[0] in "01xz" and len(tok) > 1:
            changes.setdefault(tok[1:], []).append((t, 1 if tok[0] == "1" else 0))
    signals = {}
    for code, ns in names.items():
        for n in ns:
            signals[n] = changes.get(code, [])
    return timescale, signals


def signal(signals, suffix):
    hits = [n for n in signals if n.endswith("." + suffix)]
    if not hits:
        raise AssertionError(f"no signal *.{suffix} in the VCD")
    return signals[min(hits, key=len)]


def results(folder):
    """stats.json without the wall-clock figures, and the disparity maps' names."""
    with open(os.path.join(folder, "stats.json")) as f:
        s = json.load(f)
    for k in ("wall_s", "sim_to_wall"):
        s.pop(k, None)
    return s


class BoardRun(unittest.TestCase):
    def test_window_dump_matches_the_run_and_changes_nothing(self):
        d = scratch("board")
        plain = stereovp("run", "--quiet", "--core", "rtl", "--frames", "1", "--out", os.path.join(d, "plain"))
        self.assertEqual(plain.returncode, 0, plain.stderr)
        start_us = results(os.path.join(d, "plain"))["pu"]["per_frame"][0]["start_us"]
        t0, t1 = int(start_us * 1e6) - 20 * PU_PERIOD_PS, int(start_us * 1e6) + 500 * PU_PERIOD_PS
        vcd = os.path.join(d, "pu.vcd")
        r = stereovp("run", "--quiet", "--core", "rtl", "--frames", "1", "--out", os.path.join(d, "dumped"),
                     "--vcd-rtl", vcd, "--trace-window", f"{t0}ps:{t1}ps")
        self.assertEqual(r.returncode, 0, r.stderr)
        # Dumping changes no result.
        self.assertEqual(results(os.path.join(d, "plain")), results(os.path.join(d, "dumped")))
        self.assertTrue(filecmp.cmp(os.path.join(d, "plain", "disparity_0000.png"),
                                    os.path.join(d, "dumped", "disparity_0000.png"), shallow=False))
        timescale, sig = read_vcd(vcd)
        self.assertEqual(timescale, "1ps")
        self.assertGreater(len(sig), 50)  # the core's internals, not only its pins
        clk = signal(sig, "clk")
        times = [t for t, _ in clk]
        self.assertGreaterEqual(min(times), t0)
        self.assertLessEqual(max(times), t1)
        rises = [t for t, v in clk if v == 1]
        self.assertEqual(len(rises), 521)  # every PU edge in the window (both ends included), idle ones too
        self.assertTrue(all(t % PU_PERIOD_PS == 0 for t in rises))
        self.assertTrue(all(t % PU_PERIOD_PS == PU_PERIOD_PS // 2 for t, v in clk if v == 0 and t > min(times)))
        # busy rises at the edge that samples start: the frame's start_us in stats.json.
        busy = signal(sig, "busy")
        self.assertEqual(busy[0], (min(times), 0))
        self.assertEqual(next(t for t, v in busy if v == 1), int(round(start_us * 1e6)))
        # Inputs change at the falling edge, between two rising ones.
        self.assertTrue(all(t % PU_PERIOD_PS == PU_PERIOD_PS // 2 for t, _ in signal(sig, "l_empty")[1:]))

    def test_bad_input(self):
        d = scratch("bad")
        cases = [
            (["--vcd-rtl", os.path.join(d, "x.vcd")], "needs --core rtl"),
            (["--core", "rtl", "--vcd-rtl", os.path.join(d, "no", "such", "x.vcd")], "does not exist"),
            (["--core", "rtl", "--vcd-rtl", os.path.join(d, "x.vcd"), "--trace-window", "2ms:1ms"], "ends before it starts"),
            (["--core", "rtl", "--vcd-rtl", os.path.join(d, "x.vcd"), "--trace-window", "1:2ms"], "no unit"),
            (["--core", "rtl", "--vcd-rtl", os.path.join(d, "x.vcd"), "--trace-window", "1ms"], "T0:T1"),
        ]
        for args, message in cases:
            out = os.path.join(d, "out")
            r = stereovp("run", "--frames", "1", "--out", out, *args)
            self.assertEqual(r.returncode, 2, (args, r.stderr))
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
            self.assertTrue(r.stderr.startswith("stereovp: error: ") and message in r.stderr, r.stderr)
            self.assertFalse(os.path.exists(out), args)
            self.assertFalse(os.path.exists(os.path.join(d, "x.vcd")), args)


class Match(unittest.TestCase):
    def test_whole_frame(self):
        d = scratch("match")
        self.assertEqual(stereovp("scene", "--out", d, "--width", "48", "--height", "24", "--range", "16").returncode, 0)
        pair = ["match", "--left", os.path.join(d, "left.png"), "--right", os.path.join(d, "right.png"), "--arch", "1",
                "--impl", "rtl"]
        r = stereovp(*pair, "--out", os.path.join(d, "a.png"), "--vcd-rtl", os.path.join(d, "m.vcd"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(stereovp(*pair, "--out", os.path.join(d, "b.png")).returncode, 0)
        self.assertTrue(filecmp.cmp(os.path.join(d, "a.png"), os.path.join(d, "b.png"), shallow=False))
        cycles = int(r.stdout.split("rtl: cycles ")[1].split(",")[0])
        _, sig = read_vcd(os.path.join(d, "m.vcd"))
        self.assertEqual(len([t for t, v in signal(sig, "clk") if v == 1]), cycles)
        self.assertEqual(signal(sig, "frame_count")[-1][1], 1)
        bad = stereovp("match", "--left", os.path.join(d, "left.png"), "--right", os.path.join(d, "right.png"), "--arch",
                       "1", "--out", os.path.join(d, "c.png"), "--vcd-rtl", os.path.join(d, "c.vcd"))
        self.assertEqual(bad.returncode, 2)
        self.assertIn("--vcd-rtl needs --impl rtl", bad.stderr)
        self.assertFalse(os.path.exists(os.path.join(d, "c.vcd")))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:])
