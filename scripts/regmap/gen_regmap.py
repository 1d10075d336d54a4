#!/usr/bin/env python3
"""Generates the three views of the register map from platform/regmap.json:

  --cxx FILE   C++ declarations for the models (stereovp::regmap, models/bus/register_desc.h types)
  --c FILE     the firmware's C header (offsets, block bases, field shifts and masks)
  --md FILE    docs/register-map.md

The JSON is checked first: offsets aligned and inside the block, no two registers at one offset,
fields inside 32 bits and not overlapping, reset values inside the implemented bits, known access
rights. Any problem is an error naming the register, and the script exits 1.
"""
import argparse
import json
import sys

ACCESS = {"rw": "kReadWrite", "ro": "kReadOnly", "wo": "kWriteOnly"}
ACCESS_TEXT = {"rw": "read/write", "ro": "read-only", "wo": "write-only"}


class MapError(Exception):
    pass


def num(v, what):
    try:
        return int(v, 0) if isinstance(v, str) else int(v)
    except ValueError:
        raise MapError(f"{what}: '{v}' is not a number")


def parse_bits(bits, what):
    parts = str(bits).split(":")
    hi = num(parts[0], what)
    lo = num(parts[1], what) if len(parts) == 2 else hi
    if len(parts) > 2 or lo > hi or hi > 31 or lo < 0:
        raise MapError(f"{what}: bad bit range '{bits}'")
    return lo, hi - lo + 1


def parse_fields(fields, what):
    """Fields with their bit positions, checked not to overlap; and the union of their masks."""
    fl, used = [], 0
    for fd in fields:
        lo, w = parse_bits(fd["bits"], f"{what}.{fd['name']}")
        mask = ((1 << w) - 1) << lo
        if used & mask:
            raise MapError(f"{what}.{fd['name']}: overlaps another field")
        used |= mask
        fl.append({"name": fd["name"], "lsb": lo, "width": w, "mask": mask, "doc": fd.get("doc", "")})
    return fl, used


def load(path):
    with open(path) as f:
        doc = json.load(f)
    field_sets = doc.get("field_sets", {})
    block_size = num(doc["block_size"], "block_size")
    types = {}
    for tname, t in doc["types"].items():
        regs = []

        def add(r, offset, name, group=None, index=None):
            what = f"{tname}.{name}"
            acc = r.get("access")
            if acc not in ACCESS:
                raise MapError(f"{what}: access '{acc}' is not one of {', '.join(ACCESS)}")
            fields = r.get("fields", [])
            if isinstance(fields, str):
                if fields not in field_sets:
                    raise MapError(f"{what}: unknown field set '{fields}'")
                fields = field_sets[fields]
            fl, used = parse_fields(fields, what)
            width = num(r.get("width", 32), f"{what}.width")
            implemented = used if fl else (0xFFFFFFFF if width == 32 else (1 << width) - 1)
            # "version": the map's own version (BOARD.VERSION), so it is written down once.
            reset = num(doc["version"] if r.get("reset") == "version" else r.get("reset", 0), f"{what}.reset")
            if reset & ~implemented & 0xFFFFFFFF:
                raise MapError(f"{what}: reset 0x{reset:X} sets bits outside its fields/width")
            if offset % 4 or offset >= block_size:
                raise MapError(f"{what}: offset 0x{offset:X} is not word aligned inside the block")
            regs.append({"name": name, "base_name": r["name"], "offset": offset, "access": acc, "reset": reset,
                         "mask": implemented, "volatile": bool(r.get("volatile", False)), "fields": fl,
                         "doc": r.get("doc", ""), "group": group, "index": index})

        for r in t.get("registers", []):
            add(r, num(r["offset"], f"{tname}.{r['name']}.offset"), r["name"])
        groups = []
        for g in t.get("groups", []):
            count, goff, stride = num(g["count"], "count"), num(g["offset"], "offset"), num(g["stride"], "stride")
            for i in range(count):
                for r in g["registers"]:
                    add(r, goff + i * stride + num(r["offset"], "offset"), f"{g['name']}{i}_{r['name']}", g["name"], i)
            # The group's register layout, as checked for instance 0: offsets inside the group.
            layout = [{"name": r["base_name"], "offset": r["offset"] - goff, "fields": r["fields"]}
                      for r in regs if r["group"] == g["name"] and r["index"] == 0]
            groups.append({"name": g["name"], "count": count, "offset": goff, "stride": stride, "doc": g.get("doc", ""),
                           "registers": layout})
        seen = {}
        for r in regs:
            if r["offset"] in seen:
                raise MapError(f"{tname}: {r['name']} and {seen[r['offset']]} share offset 0x{r['offset']:X}")
            seen[r["offset"]] = r["name"]
        regs.sort(key=lambda r: r["offset"])
        types[tname] = {"name": tname, "doc": t.get("doc", ""), "regs": regs, "groups": groups}
    blocks, bases = [], {}
    for b in doc["blocks"]:
        if b["type"] not in types:
            raise MapError(f"block {b['name']}: unknown type '{b['type']}'")
        base = num(b["base"], f"block {b['name']}")
        if base % block_size or base in bases:
            raise MapError(f"block {b['name']}: base 0x{base:X} is not a free multiple of the block size")
        bases[base] = b["name"]
        blocks.append({"name": b["name"], "type": b["type"], "base": base})
    return {"name": doc["name"], "version": num(doc["version"], "version"), "doc": doc.get("doc", ""),
            "mmio_base": num(doc["mmio_base"], "mmio_base"), "block_size": block_size, "types": types,
            "blocks": blocks, "field_sets": {k: parse_fields(v, k)[0] for k, v in field_sets.items()}}


def cstr(s):
    return json.dumps(s)


HEADER = "Generated by scripts/regmap/gen_regmap.py from platform/regmap.json: do not edit."


def gen_cxx(m):
    o = [f"// {HEADER}", "#pragma once", "#include <cstdint>", "", '#include "bus/register_desc.h"', "",
         "namespace stereovp::regmap {", "",
         f"inline constexpr std::uint32_t kMmioBase = 0x{m['mmio_base']:08X}u;  // bare-metal address of the window",
         f"inline constexpr std::uint32_t kBlockSize = 0x{m['block_size']:X}u;",
         f"inline constexpr std::uint32_t kVersion = 0x{m['version']:08X}u;", ""]
    for t in m["types"].values():
        tn = t["name"]
        for r in t["regs"]:
            if r["fields"]:
                o.append(f"inline constexpr FieldDesc kFields_{tn}_{r['name']}[] = {{")
                for f in r["fields"]:
                    o.append(f"    {{{cstr(f['name'])}, {f['lsb']}, {f['width']}, {cstr(f['doc'])}}},")
                o.append("};")
        o.append(f"inline constexpr RegisterDesc kRegs_{tn}[] = {{")
        for r in t["regs"]:
            fp = f"kFields_{tn}_{r['name']}" if r["fields"] else "nullptr"
            o.append(f"    {{{cstr(r['name'])}, 0x{r['offset']:03X}u, 0x{r['reset']:08X}u, 0x{r['mask']:08X}u, "
                     f"Access::{ACCESS[r['access']]}, {'true' if r['volatile'] else 'false'}, {fp}, {len(r['fields'])}, "
                     f"{cstr(r['doc'])}}},")
        o.append("};")
        o.append(f"inline constexpr BlockType kType_{tn}{{{cstr(tn)}, kRegs_{tn}, {len(t['regs'])}, {cstr(t['doc'])}}};")
        o.append(f"namespace {tn} {{")
        singles = [r for r in t["regs"] if r["group"] is None]
        for r in singles:
            o.append(f"inline constexpr std::uint32_t {r['name']} = 0x{r['offset']:03X}u;")
            for f in r["fields"]:
                o.append(f"inline constexpr std::uint32_t {r['name']}_{f['name']}_SHIFT = {f['lsb']}u;")
                o.append(f"inline constexpr std::uint32_t {r['name']}_{f['name']}_MASK = 0x{f['mask']:08X}u;")
        for g in t["groups"]:
            o.append(f"inline constexpr std::uint32_t {g['name']}_COUNT = {g['count']}u;")
            for gr in g["registers"]:
                o.append(f"constexpr std::uint32_t {g['name']}_{gr['name']}(std::uint32_t i) {{ return 0x{g['offset']:X}u + "
                         f"0x{g['stride']:X}u * i + 0x{gr['offset']:X}u; }}")
                for f in gr["fields"]:
                    o.append(f"inline constexpr std::uint32_t {g['name']}_{gr['name']}_{f['name']}_SHIFT = {f['lsb']}u;")
                    o.append(f"inline constexpr std::uint32_t {g['name']}_{gr['name']}_{f['name']}_MASK = 0x{f['mask']:08X}u;")
        o.append(f"}}  // namespace {tn}")
        o.append("")
    o.append("inline constexpr BlockInstance kBlocks[] = {")
    for b in m["blocks"]:
        o.append(f"    {{{cstr(b['name'])}, &kType_{b['type']}, 0x{b['base']:05X}u}},")
    o.append("};")
    for b in m["blocks"]:
        o.append(f"inline constexpr std::uint32_t k{''.join(w.capitalize() for w in b['name'].split('_'))}Base = 0x{b['base']:05X}u;")
    sets = m["field_sets"]
    for sname, fields in sets.items():
        o.append(f"inline constexpr FieldDesc kFieldSet_{sname}[] = {{")
        for f in fields:
            o.append(f"    {{{cstr(f['name'])}, {f['lsb']}, {f['width']}, {cstr(f['doc'])}}},")
        o.append("};")
        o.append(f"namespace {sname} {{")
        for f in fields:
            o.append(f"inline constexpr std::uint32_t {f['name']} = 0x{f['mask']:08X}u;")
        o.append(f"}}  // namespace {sname}")
    o += ["", "}  // namespace stereovp::regmap", ""]
    return "\n".join(o)


def gen_c(m):
    o = [f"/* {HEADER} */", "#ifndef STEREOVP_REGS_H", "#define STEREOVP_REGS_H", "",
         f"#define SVP_MMIO_BASE 0x{m['mmio_base']:08X}u /* bare-metal address of the MMIO window */",
         f"#define SVP_REGMAP_VERSION 0x{m['version']:08X}u", "", "/* Block bases (bus addresses inside the window). */"]
    for b in m["blocks"]:
        o.append(f"#define SVP_{b['name'].upper()}_BASE 0x{b['base']:05X}u")
    for t in m["types"].values():
        T = t["name"].upper()
        o += ["", f"/* {t['name']}: offsets inside a block of this type, reset values, fields. */"]
        for r in t["regs"]:
            if r["group"] is not None:
                continue
            R = f"SVP_{T}_{r['name']}"
            o.append(f"#define {R} 0x{r['offset']:03X}u /* {ACCESS_TEXT[r['access']]} */")
            o.append(f"#define {R}_RESET 0x{r['reset']:08X}u")
            for f in r["fields"]:
                o.append(f"#define {R}_{f['name']}_SHIFT {f['lsb']}u")
                o.append(f"#define {R}_{f['name']}_MASK 0x{f['mask']:08X}u")
        for g in t["groups"]:
            o.append(f"#define SVP_{T}_{g['name']}_COUNT {g['count']}u")
            for gr in g["registers"]:
                o.append(f"#define SVP_{T}_{g['name']}_{gr['name']}(i) (0x{g['offset']:X}u + 0x{g['stride']:X}u * (unsigned)(i) + 0x{gr['offset']:X}u)")
                for f in gr["fields"]:
                    o.append(f"#define SVP_{T}_{g['name']}_{gr['name']}_{f['name']}_SHIFT {f['lsb']}u")
                    o.append(f"#define SVP_{T}_{g['name']}_{gr['name']}_{f['name']}_MASK 0x{f['mask']:08X}u")
    for sname, fields in m["field_sets"].items():
        o += ["", f"/* {sname} */"]
        for f in fields:
            o.append(f"#define SVP_{sname.upper()}_{f['name']} 0x{f['mask']:08X}u")
    o += ["", "#endif /* STEREOVP_REGS_H */", ""]
    return "\n".join(o)


def gen_md(m):
    o = ["# Register map", "", f"<!-- {HEADER} -->", "", m["doc"], "",
         f"Bare-metal window base 0x{m['mmio_base']:08X} (the HAL's volatile-pointer back end adds it); "
         f"the virtual platform's router decodes bus addresses from 0. Register-map version "
         f"0x{m['version']:08X}. *Volatile* registers change by hardware: the firmware runner synchronises "
         "SystemC time before reading them (docs/firmware.md).", "",
         "## Blocks", "", "| base | block | type |", "|---|---|---|"]
    for b in m["blocks"]:
        o.append(f"| 0x{b['base']:05X} | `{b['name']}` | [{b['type']}](#{b['type']}) |")
    for t in m["types"].values():
        o += ["", f"## {t['name']}", "", t["doc"], ""]
        for g in t["groups"]:
            o += [f"Group `{g['name']}0..{g['count'] - 1}`: {g['doc']}", ""]
        o += ["| offset | register | access | reset | description |", "|---|---|---|---|---|"]
        for r in t["regs"]:
            if r["group"] is not None and r["index"] > 0:
                continue
            name = r["name"] if r["group"] is None else f"{r['group']}n_{r['base_name']}"
            off = f"0x{r['offset']:03X}" if r["group"] is None else f"0x{r['offset']:03X} + 0x{next(g for g in t['groups'] if g['name'] == r['group'])['stride']:X}·n"
            acc = ACCESS_TEXT[r["access"]] + (", volatile" if r["volatile"] else "")
            desc = r["doc"]
            if r["fields"]:
                desc += " Fields: " + "; ".join(
                    f"`{f['name']}` [{f['lsb'] + f['width'] - 1}:{f['lsb']}]" + (f" {f['doc']}" if f["doc"] else "")
                    if f["width"] > 1 else f"`{f['name']}` [{f['lsb']}]" + (f" {f['doc']}" if f["doc"] else "")
                    for f in r["fields"])
            o.append(f"| {off} | `{name}` | {acc} | 0x{r['reset']:X} | {desc} |")
    o.append("")
    return "\n".join(o)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("regmap")
    ap.add_argument("--cxx")
    ap.add_argument("--c")
    ap.add_argument("--md")
    a = ap.parse_args()
    try:
        m = load(a.regmap)
    except (MapError, KeyError, json.JSONDecodeError) as e:
        print(f"gen_regmap: {a.regmap}: {e}", file=sys.stderr)
        return 1
    for path, gen in ((a.cxx, gen_cxx), (a.c, gen_c), (a.md, gen_md)):
        if path:
            text = gen(m)
            try:
                with open(path) as f:
                    if f.read() == text:
                        continue  # unchanged: keep the timestamp, avoid rebuilds
            except OSError:
                pass
            with open(path, "w") as f:
                f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
