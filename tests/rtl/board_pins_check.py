#!/usr/bin/env python3
"""Consistency of the DE2-70 top's pins and its Quartus settings (issue 16 §4).

    board_pins_check.py ROOT      check rtl/board/de2_70/de2_70.qsf against rtl/board/de2_70_top.v
    board_pins_check.py --self-test ROOT
                                  also show that each broken variant of the .qsf is rejected

Every top-level port bit has exactly one pin location, every name a location or instance
assignment names is a port bit (or a whole port), no pin location is used twice, and every source
file the .qsf lists exists. The port list comes from Verilator's XML view of the top (its pin list:
without STEREOVP_SIM_CLOCKS).
"""
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET


def qsf_sources(root, qsf_path):
    base = os.path.dirname(qsf_path)
    files = []
    for line in open(qsf_path):
        m = re.match(r"\s*set_global_assignment\s+-name\s+(VERILOG_FILE|SDC_FILE)\s+(\S+)", line)
        if m:
            files.append(os.path.normpath(os.path.join(base, m.group(2))))
    return files


def top_ports(root, sources):
    """{port: (dir, [bit names])} of de2_70_top."""
    with tempfile.TemporaryDirectory() as tmp:
        ts = os.path.join(tmp, "timescale.v")
        with open(ts, "w") as f:
            f.write("`timescale 1ps/1ps\n")
        cmd = ["verilator", "--xml-only", "--timing", "-Wno-fatal", "-Wno-lint", "-Wno-style",
               "--top-module", "de2_70_top", "-GARCH=2", "-GLINE_WIDTH=64", "-GLINES=8",
               "--Mdir", tmp, ts] + sources
        subprocess.run(cmd, cwd=root, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        tree = ET.parse(os.path.join(tmp, "Vde2_70_top.xml")).getroot()
    dtypes = {d.get("id"): d for d in tree.iter() if d.tag.endswith("dtype")}
    top = next(m for m in tree.iter("module") if m.get("name") == "de2_70_top")
    ports = {}
    for v in top.findall("var"):
        if not v.get("dir"):
            continue
        d = dtypes[v.get("dtype_id")]
        name = v.get("name")
        if d.get("left") is None:
            bits = [name]
        else:
            lo, hi = sorted((int(d.get("left")), int(d.get("right"))))
            bits = [f"{name}[{i}]" for i in range(lo, hi + 1)]
        ports[name] = (v.get("dir"), bits)
    return ports


def parse_qsf(lines):
    """[(kind, location or None, target)] of the location and instance assignments."""
    out = []
    for line in lines:
        line = line.split("#", 1)[0].strip()
        m = re.match(r"set_location_assignment\s+(\S+)\s+-to\s+(\S+)$", line)
        if m:
            out.append(("location", m.group(1), m.group(2)))
            continue
        m = re.match(r"set_instance_assignment\s+.*-to\s+(\S+)", line)
        if m:
            out.append(("instance", None, m.group(1)))
    return out


def check(ports, lines, sources_exist=True):
    errors = []
    bits = {b for _, bl in ports.values() for b in bl}
    names = bits | set(ports)
    by_bit, by_loc = {}, {}
    for kind, loc, target in parse_qsf(lines):
        target = target.strip('"{}')
        if target not in names:
            errors.append(f"{kind} assignment to {target}: not a port of de2_70_top")
            continue
        if kind != "location":
            continue
        if target not in bits:
            errors.append(f"location {loc} -to {target}: a whole bus, assign each bit")
            continue
        by_bit.setdefault(target, []).append(loc)
        by_loc.setdefault(loc, []).append(target)
    for b in sorted(bits):
        n = len(by_bit.get(b, []))
        if n != 1:
            errors.append(f"port bit {b}: {n} pin locations")
    for loc, targets in sorted(by_loc.items()):
        if len(targets) > 1:
            errors.append(f"location {loc} used {len(targets)} times: {', '.join(targets)}")
    if not sources_exist:
        errors.append("source files missing")
    return errors


def self_test(ports, lines):
    """Each variant breaks one rule: check() must report it."""
    locs = [i for i, l in enumerate(lines) if l.startswith("set_location_assignment")]
    first, second = locs[0], locs[1]
    loc2 = lines[second].split()[1]
    variants = {
        "a port bit without a pin": lines[:first] + lines[first + 1:],
        "a port bit with two pins": lines + [lines[first].replace(lines[first].split()[1], "PIN_A1")],
        "a location used twice": lines[:first] + [lines[first].replace(lines[first].split()[1], loc2)]
                                 + lines[first + 1:],
        "a name that is not a port": lines + ["set_location_assignment PIN_A1 -to oNOT_A_PORT\n"],
        "an instance assignment to a name that is not a port":
            lines + ["set_instance_assignment -name IO_STANDARD \"3.3-V LVTTL\" -to iNOT_A_PORT\n"],
    }
    bad = 0
    for what, v in variants.items():
        if not check(ports, v):
            print(f"board_pins_check: self-test: {what} was accepted", file=sys.stderr)
            bad += 1
    return bad


def main(argv):
    selftest = "--self-test" in argv
    args = [a for a in argv[1:] if a != "--self-test"]
    root = os.path.abspath(args[0] if args else ".")
    qsf = os.path.join(root, "rtl/board/de2_70/de2_70.qsf")
    lines = open(qsf).readlines()
    srcs = qsf_sources(root, qsf)
    missing = [s for s in srcs if not os.path.exists(s)]
    for s in missing:
        print(f"board_pins_check: {os.path.relpath(s, root)} listed in the .qsf does not exist",
              file=sys.stderr)
    verilog = [os.path.relpath(s, root) for s in srcs if s.endswith(".v")]
    ports = top_ports(root, verilog)
    errors = check(ports, lines, not missing)
    for e in errors:
        print(f"board_pins_check: {e}", file=sys.stderr)
    nbits = sum(len(b) for _, b in ports.values())
    if errors:
        return 1
    if selftest and self_test(ports, lines):
        return 1
    print(f"board_pins_check: {len(ports)} ports, {nbits} pins, each assigned once"
          + (" (self-test: 5 broken variants rejected)" if selftest else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
