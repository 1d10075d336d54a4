#!/usr/bin/env python3
"""Compiles platform/regmap.rdl (SystemRDL 2.0) and writes every view of the register map under ROOT:

  platform/generated/regmap_gen.h       the models' C++ tables (export_tables.py)
  platform/generated/stereovp_regmap.h  the firmware's C header (peakrdl-cheader)
  platform/generated/stereovp_regs.h    the names sw/ uses, defined by stereovp_regmap.h (export_tables.py)
  platform/generated/stereovp.xml       IP-XACT (IEEE 1685-2014) for EDA tools (peakrdl-ipxact)
  docs/register-map.md                  the reference (an overview, then peakrdl-markdown)

With --html DIR also the browsable peakrdl-html pages (not committed: megabytes of scripts).
A description the compiler refuses stops with the compiler's message; one the tables cannot express
(regmap_model.py) with a message naming the register. Either way the exit status is 1 and no file
is written. Files whose text is unchanged are not rewritten (their timestamps stay).
"""
import argparse
import os
import sys
import tempfile

from peakrdl_cheader.c_standards import CStandard
from peakrdl_cheader.exporter import CHeaderExporter
from peakrdl_ipxact import IPXACTExporter
from peakrdl_markdown import MarkdownExporter

import export_tables
import regmap_model

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
CHEADER = "stereovp_regmap.h"
OUTPUTS = ("platform/generated/regmap_gen.h", f"platform/generated/{CHEADER}", "platform/generated/stereovp_regs.h",
           "platform/generated/stereovp.xml", "docs/register-map.md")


def _through_file(name, export):
    """The text an exporter writes to a file of this name (its include guard, its suffix check)."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, name)
        export(path)
        with open(path, encoding="utf-8") as f:
            return f.read()


def _volatile_regs(t):
    """The volatile registers of a block type, a group's once."""
    return [f"`{r['name']}`" if r["group"] is None else f"`{r['group']}[n].{r['base_name']}`"
            for r in t["regs"] if r["volatile"] and not r["index"]]


def markdown(m, root):
    blocks = "\n".join(f"| 0x{b['base']:05X} | `{b['name']}` | {b['type']} |" for b in m["blocks"])
    volatile = "; ".join(f"{t['name']} " + ", ".join(_volatile_regs(t)) for t in m["types"].values() if _volatile_regs(t))
    head = ["# Register map", "", f"<!-- {export_tables.HEADER} -->", "",
            f"Bare-metal window base 0x{m['mmio_base']:08X} (the HAL's volatile-pointer back end adds it); the virtual "
            f"platform's router decodes bus addresses from 0. Every block has 0x{m['block_size']:X} bytes. Register-map "
            f"version 0x{m['version']:08X}.", "",
            "*Volatile* registers are those the hardware writes (SystemRDL `hw = w`): the firmware runner synchronises "
            f"SystemC time before reading them (docs/firmware.md). By block type: {volatile}.", "",
            "The firmware's C header is `platform/generated/stereovp_regs.h` (over peakrdl-cheader's "
            f"`{CHEADER}`), the models' tables `platform/generated/regmap_gen.h`, the IP-XACT export "
            "`platform/generated/stereovp.xml`. Below, the map as peakrdl-markdown writes it.", "",
            "| base | block | type |", "|---|---|---|", blocks, "", ""]
    return "\n".join(head) + _through_file("register-map.md", lambda p: MarkdownExporter().export(root.top, p))


def views(root, m):
    """Every committed view: path relative to ROOT -> text."""
    version = f"{m['version'] >> 16}.{m['version'] & 0xFFFF}"

    cheader = _through_file(CHEADER, lambda p: CHeaderExporter().export(root, p, std=CStandard.gnu11))
    ipxact = _through_file("stereovp.xml", lambda p: IPXACTExporter(
        vendor="stereovp", library="stereovp", version=version).export(root.top, p))
    return dict(zip(OUTPUTS, (export_tables.cxx_tables(m), cheader, export_tables.c_names(m, CHEADER), ipxact,
                              markdown(m, root))))


def write_if_changed(path, text):
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    except OSError:
        pass
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rdl", default=os.path.join(REPO, "platform", "regmap.rdl"))
    ap.add_argument("--out", default=REPO, help="root the views are written under (default: the repository)")
    ap.add_argument("--html", help="also write peakrdl-html pages into this directory")
    a = ap.parse_args()
    try:
        root = regmap_model.compile_rdl(a.rdl)
        m = regmap_model.load(root)
        texts = views(root, m)  # all of them before any is written
    except regmap_model.RDLCompileError:
        return 1  # the compiler (or an exporter, through it) printed its messages
    except regmap_model.MapError as e:
        print(f"generate: {a.rdl}: error: {e}", file=sys.stderr)
        return 1
    for rel, text in texts.items():
        write_if_changed(os.path.join(a.out, rel), text)
    if a.html:
        from peakrdl_html import HTMLExporter  # optional: only for the browsable pages

        HTMLExporter().export(root, a.html)
    return 0


if __name__ == "__main__":
    sys.exit(main())
