#!/usr/bin/env python3
"""The register-map generator refuses inconsistent maps with a message naming the register, and
the committed docs/register-map.md is what it generates from platform/regmap.json."""
import json
import os
import subprocess
import sys
import tempfile

ROOT = sys.argv[1]
GEN = os.path.join(ROOT, "scripts", "regmap", "gen_regmap.py")
MAP = os.path.join(ROOT, "platform", "regmap.json")
failures = 0


def gen(doc, *args):
    with tempfile.TemporaryDirectory() as d:
        p = os.path.join(d, "m.json")
        with open(p, "w") as f:
            json.dump(doc, f)
        r = subprocess.run([sys.executable, GEN, p, *args], capture_output=True, text=True)
        return r.returncode, r.stderr


def expect_error(name, mutate, needle):
    global failures
    doc = json.load(open(MAP))
    mutate(doc)
    rc, err = gen(doc, "--c", os.devnull)
    if rc != 1 or needle not in err:
        print(f"FAIL {name}: rc={rc} stderr={err!r}")
        failures += 1
    else:
        print(f"ok   {name}: {err.strip()}")


def regs(doc, t):
    return doc["types"][t]["registers"]


expect_error("shared offset", lambda d: regs(d, "pu")[1].update(offset="0x00"), "share offset")
expect_error("misaligned", lambda d: regs(d, "pu")[1].update(offset="0x06"), "not word aligned")
expect_error("bad access", lambda d: regs(d, "pu")[1].update(access="rx"), "access 'rx'")
expect_error("overlapping fields", lambda d: regs(d, "pu")[0]["fields"].append({"name": "X", "bits": "1:0"}), "overlaps")
expect_error("reset outside fields", lambda d: regs(d, "pu")[1].update(reset="0x100"), "outside its fields")
expect_error("unknown type", lambda d: d["blocks"].append({"name": "x", "type": "nope", "base": "0x0F000"}), "unknown type")
expect_error("block collision", lambda d: d["blocks"].append({"name": "x", "type": "pu", "base": "0x07000"}), "not a free multiple")

with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "register-map.md")
    subprocess.run([sys.executable, GEN, MAP, "--md", out], check=True)
    if open(out).read() != open(os.path.join(ROOT, "docs", "register-map.md")).read():
        print("FAIL docs/register-map.md is stale: run python3 scripts/regmap/gen_regmap.py platform/regmap.json "
              "--md docs/register-map.md")
        failures += 1
    else:
        print("ok   docs/register-map.md is current")
sys.exit(1 if failures else 0)
