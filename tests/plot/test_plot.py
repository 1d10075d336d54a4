"""scripts/plot_run.py (docs/plots.md): the plots of a hand-made trace and of real runs, the numbers
they are drawn from checked against stats.json, and bad input.

Usage: test_plot.py STEREOVP_BINARY SOURCE_DIR [unittest options]
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import matplotlib.image

from fixture import make_fixture

BIN, SOURCE = sys.argv[1], sys.argv[2]
SCRIPT = os.path.join(SOURCE, "scripts", "plot_run.py")


def scratch(name):
    d = os.path.join(tempfile.gettempdir(), f"stereovp_plot_{os.getpid()}_{name}")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def read(path):
    with open(path) as f:
        return f.read()


def plot(*args):
    return subprocess.run(["/usr/bin/python3", SCRIPT, *args], capture_output=True, text=True)


def stereovp(*args):
    return subprocess.run([BIN, *args], capture_output=True, text=True)


class PlotChecks(unittest.TestCase):
    def assert_image(self, path):
        """A PNG that decodes, of a real size, with more than a blank canvas on it."""
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", path)
        img = matplotlib.image.imread(path)
        self.assertGreater(img.shape[0], 200, path)
        self.assertGreater(img.shape[1], 400, path)
        colours = {tuple(px) for px in img[:: max(1, img.shape[0] // 200), :: max(1, img.shape[1] // 200)].reshape(-1, img.shape[2])}
        self.assertGreater(len(colours), 8, path)
        # Not nearly all background: drawn pixels cover a visible part of the canvas.
        self.assertGreater(float((img[..., :3].mean(axis=2) < 0.9).mean()), 0.01, path)

    def assert_plots(self, folder, names):
        out = os.path.join(folder, "plots")
        index = read(os.path.join(out, "index.html"))
        for n in names:
            self.assert_image(os.path.join(out, n))
            self.assertIn(f'src="{n}"', index)
        summary = os.path.join(out, "summary.json")
        return json.loads(read(summary)) if os.path.exists(summary) else None

    def assert_matches_stats(self, summary, stats, ports):
        for name in ports:
            p = stats["ports"][name]
            self.assertEqual(summary["ports"][name]["bursts"], p["bursts"], name)
            self.assertEqual(summary["ports"][name]["words"], p["words"], name)
            self.assertEqual(summary["fifos"][name]["max_words"], p["fifo"]["high_water"], name)
            self.assertEqual(summary["fifos"][name]["overflows"], p["fifo"]["overflow"]["count"], name)
            self.assertEqual(summary["fifos"][name]["underflows"], p["fifo"]["underflow"]["count"], name)
        self.assertEqual(summary["pu"]["frames"], stats["pu"]["frames"])
        self.assertEqual(summary["pu"]["cycles"], [f["cycles"] for f in stats["pu"]["per_frame"]])


class HandMadeTrace(PlotChecks):
    def test_plots_and_their_numbers(self):
        for gz in (False, True):
            d = scratch(f"fixture_{gz}")
            stats = make_fixture(d, gz=gz)
            r = plot(d)
            self.assertEqual(r.returncode, 0, r.stderr)
            summary = self.assert_plots(d, ["fifo_occupancy.png", "bandwidth.png", "pu_stalls.png", "frames.png"])
            self.assert_matches_stats(summary, stats, ["camera_left", "vga"])
            self.assertEqual(summary["pu"]["stall_intervals"], 7)
            self.assertAlmostEqual(summary["fifos"]["camera_left"]["first_loss_us"], 110.5)

    def test_explicit_trace_outside_the_folder(self):
        src, d = scratch("elsewhere_src"), scratch("elsewhere")
        stats = make_fixture(src)
        shutil.move(os.path.join(src, "stats.json"), os.path.join(d, "stats.json"))
        r = plot(d, "--trace", os.path.join(src, "trace.json"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_matches_stats(self.assert_plots(d, ["fifo_occupancy.png"]), stats, ["camera_left", "vga"])


class RealRun(PlotChecks):
    def test_lossy_run_with_a_trace(self):
        # At 38 MHz the camera FIFOs overflow: the marks, the counts and the first loss against stats.json.
        d = scratch("lossy")
        r = stereovp("run", "--quiet", "--frames", "1", "--out", d, "--trace", os.path.join(d, "trace.json.gz"),
                     "--set", "clocks.sram_mhz=38")
        self.assertEqual(r.returncode, 4, r.stderr)
        r = plot(d)
        self.assertEqual(r.returncode, 0, r.stderr)
        summary = self.assert_plots(d, ["fifo_occupancy.png", "bandwidth.png", "pu_stalls.png", "frames.png"])
        stats = json.loads(read(os.path.join(d, "stats.json")))
        ports = [n for n, p in stats["ports"].items() if "fifo" in p]
        self.assertEqual(len(ports), 6)
        self.assert_matches_stats(summary, stats, ports)
        left = stats["ports"]["camera_left"]["fifo"]["overflow"]
        self.assertGreater(left["count"], 0)
        self.assertAlmostEqual(summary["fifos"]["camera_left"]["first_loss_us"], left["first_us"], places=3)

    def test_windowed_run(self):
        d = scratch("window")
        r = stereovp("run", "--quiet", "--frames", "1", "--out", d, "--trace", os.path.join(d, "t.json"),
                     "--trace-window", "24ms:26ms")
        self.assertEqual(r.returncode, 0, r.stderr)
        r = plot(d)
        self.assertEqual(r.returncode, 0, r.stderr)
        summary = self.assert_plots(d, ["fifo_occupancy.png", "bandwidth.png", "frames.png"])
        self.assertEqual(summary["span_us"], [24000.0, 26000.0])
        self.assertGreater(summary["ports"]["pu_left"]["bursts"], 0)
        self.assertLess(summary["ports"]["pu_left"]["bursts"], json.loads(read(os.path.join(d, "stats.json")))["ports"]["pu_left"]["bursts"])


class BadInput(PlotChecks):
    def assert_refused(self, folder, *extra):
        r = plot(folder, *extra)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertTrue(r.stderr.startswith("plot_run: error: "), r.stderr)
        self.assertFalse(os.path.exists(os.path.join(folder, "plots")))
        return r.stderr

    def test_no_trace(self):
        d = scratch("empty")
        self.assertIn("no trace", self.assert_refused(d))
        with open(os.path.join(d, "stats.json"), "w") as f:
            json.dump({"ports": {}}, f)
        self.assertIn("no trace", self.assert_refused(d))
        self.assert_refused(os.path.join(d, "missing"))

    def test_unreadable_files(self):
        d = scratch("broken")
        with open(os.path.join(d, "trace.json"), "w") as f:
            f.write('{"traceEvents": [')
        self.assertIn("cannot read", self.assert_refused(d))
        os.remove(os.path.join(d, "trace.json"))
        with open(os.path.join(d, "trace.json.gz"), "wb") as f:
            f.write(b"not gzip at all")
        self.assertIn("cannot read", self.assert_refused(d))
        os.remove(os.path.join(d, "trace.json.gz"))
        self.assertIn("cannot read", self.assert_refused(d, "--trace", os.path.join(d, "nothing.json")))
        with open(os.path.join(d, "t.json"), "w") as f:
            json.dump({"traceEvents": [{"ph": "C", "cat": "fifo", "name": "vga", "ts": 1, "args": {}}]}, f)
        self.assertIn("malformed", self.assert_refused(d))


class ContentionSearch(PlotChecks):
    def test_words_lost_against_sram_clock(self):
        d = scratch("min_clock")
        r = stereovp("contention", "--find-min-clock", "--frames", "1", "--json", os.path.join(d, "min.json"))
        self.assertEqual(r.returncode, 0, r.stderr)
        r = plot(d)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_plots(d, ["min_clock.png"])
        index = read(os.path.join(d, "plots", "index.html"))
        self.assertIn(str(json.loads(read(os.path.join(d, "min.json")))["min_clock_mhz"]), index)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + sys.argv[3:])
