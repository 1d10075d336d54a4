"""Compiles platform/regmap.rdl with systemrdl-compiler and reads it into the plain model the
project's exporters write from (block types, registers, groups, field sets), with the checks the
compiler does not make itself.

The compiler refuses overlapping registers or fields, unknown properties, resets wider than their
field and meaningless sw/hw combinations, and prints its own message. On top of that the model
needs what the C++ tables (models/bus/register_desc.h) can express: 32-bit registers at word-aligned
offsets, blocks at multiples of the block size and no larger, one software access right per
register (read/write, read-only, write-only), an explicit reset on every field, no side effects the
tables cannot carry (they live in the models' callbacks), register groups as one-level register-file
arrays, and field sets that are the same in every register using them. Any problem raises MapError
naming the register.
"""
from systemrdl import RDLCompiler, RDLCompileError
from systemrdl.node import AddrmapNode, RegfileNode, RegNode
from systemrdl.rdltypes import AccessType

# SystemRDL software access -> the tables' access right.
ACCESS = {AccessType.rw: "rw", AccessType.r: "ro", AccessType.w: "wo"}

# Field behaviour the tables cannot carry: the block's callbacks implement it, desc says it.
SIDE_EFFECTS = ("onread", "onwrite", "singlepulse", "counter", "intr", "hwclr", "hwset", "swmod", "swacc")


class MapError(Exception):
    pass


def compile_rdl(path):
    """The elaborated root node; RDLCompileError after the compiler printed its messages."""
    rdlc = RDLCompiler()
    rdlc.compile_file(path)
    return rdlc.elaborate()


def _udp(node, name):
    value = node.get_property(name)
    if value is None:
        raise MapError(f"{node.get_path()}: property '{name}' is not set")
    return value


def _fields(reg, what):
    """(fields, implemented mask, reset, access, volatile) of one register."""
    fl, used, reset, access, volatile = [], 0, 0, set(), False
    nodes = list(reg.fields())
    for f in nodes:
        fw = f"{what}.{f.inst_name}"
        sw = f.get_property("sw")
        if sw not in ACCESS:
            raise MapError(f"{fw}: sw = {sw.name} is not one of rw, r, w")
        access.add(ACCESS[sw])
        for prop in SIDE_EFFECTS:
            if f.get_property(prop):
                raise MapError(f"{fw}: property '{prop}' is not carried into the model tables; "
                               "implement it in the block's callbacks and say it in desc")
        r = f.get_property("reset")
        if not isinstance(r, int):
            raise MapError(f"{fw}: needs a constant reset value")
        reset |= r << f.lsb
        used |= ((1 << f.width) - 1) << f.lsb
        volatile |= f.is_hw_writable  # the hardware changes it: readers synchronise
        if f.get_property("plain_value"):
            if len(nodes) != 1:
                raise MapError(f"{fw}: a plain_value field must be its register's only field")
            continue
        fl.append({"name": f.inst_name, "lsb": f.lsb, "width": f.width, "mask": ((1 << f.width) - 1) << f.lsb,
                   "doc": f.get_property("desc") or "", "node": f})
    if len(access) != 1:
        raise MapError(f"{what}: fields with different software access ({', '.join(sorted(access))}); "
                       "the tables give one access right per register")
    return fl, used, reset, access.pop(), volatile


class _TypeReader:
    """Reads the registers and groups of one block type."""

    def __init__(self, block, field_sets):
        self.tname = block.type_name
        self.field_sets = field_sets
        self.regs, self.groups = [], []
        for child in block.children():
            if isinstance(child, RegNode):
                self.add(child, child.raw_address_offset, child.inst_name)
            elif isinstance(child, RegfileNode):
                self.add_group(child)
            else:
                raise MapError(f"{child.get_path()}: only registers and register files belong in a block")
        self.regs.sort(key=lambda r: r["offset"])

    def add(self, reg, offset, name, group=None, index=None):
        what = f"{self.tname}.{name}"
        if reg.is_array:
            raise MapError(f"{what}: register arrays are not supported; use a register-file array (a group)")
        if reg.get_property("regwidth") != 32 or reg.get_property("accesswidth") != 32:
            raise MapError(f"{what}: registers are 32-bit words (regwidth and accesswidth 32)")
        if offset % 4:
            raise MapError(f"{what}: offset 0x{offset:X} is not word aligned")
        fl, used, reset, access, volatile = _fields(reg, what)
        self.check_field_set(reg, what, fl)
        self.regs.append({"name": name, "base_name": reg.inst_name, "offset": offset, "access": access,
                          "reset": reset, "mask": used, "volatile": volatile, "fields": fl,
                          "doc": reg.get_property("desc") or "", "group": group, "index": index, "node": reg})

    def check_field_set(self, reg, what, fl):
        sname = reg.get_property("field_set")
        if sname is None:
            return
        key = [(f["name"], f["lsb"], f["width"], f["doc"]) for f in fl]
        first = self.field_sets.setdefault(sname, {"fields": fl, "key": key, "user": what, "reg": reg})
        if first["key"] != key:
            raise MapError(f"{what}: field set '{sname}' differs from its use in {first['user']}")

    def add_group(self, rf):
        what = f"{self.tname}.{rf.inst_name}"
        if not rf.is_array or len(rf.array_dimensions) != 1:
            raise MapError(f"{what}: a register file is a group: a one-dimensional array")
        count, goff, stride = rf.array_dimensions[0], rf.raw_address_offset, rf.array_stride
        layout = []
        for r in rf.children():
            if not isinstance(r, RegNode):
                raise MapError(f"{r.get_path()}: a group holds registers only")
            for i in range(count):
                self.add(r, goff + i * stride + r.raw_address_offset, f"{rf.inst_name}{i}_{r.inst_name}", rf.inst_name, i)
            layout.append({"name": r.inst_name, "offset": r.raw_address_offset, "fields": self.regs[-1]["fields"],
                           "node": r})
        self.groups.append({"name": rf.inst_name, "count": count, "offset": goff, "stride": stride,
                            "doc": rf.get_property("desc") or "", "registers": layout, "node": rf})


def _strip_nodes(x):
    """The model without its node references, to compare two blocks' types by content."""
    if isinstance(x, dict):
        return {k: _strip_nodes(v) for k, v in x.items() if k != "node"}
    if isinstance(x, list):
        return [_strip_nodes(v) for v in x]
    return x


def load(root):
    """The model of an elaborated register map."""
    top = root.top
    block_size, mmio_base, version = _udp(top, "block_size"), _udp(top, "mmio_base"), _udp(top, "map_version")
    types, blocks, field_sets = {}, [], {}
    for b in top.children():
        if not isinstance(b, AddrmapNode) or b.is_array:
            raise MapError(f"{b.get_path()}: the map holds blocks (addrmap instances, not arrays) only")
        base = b.raw_address_offset
        if base % block_size:
            raise MapError(f"block {b.inst_name}: base 0x{base:X} is not a multiple of the block size 0x{block_size:X}")
        if b.size > block_size:
            raise MapError(f"block {b.inst_name}: 0x{b.size:X} bytes do not fit in a block (0x{block_size:X})")
        t = _TypeReader(b, field_sets)
        model = {"name": t.tname, "doc": b.get_property("desc") or "", "regs": t.regs, "groups": t.groups, "node": b}
        if t.tname in types and _strip_nodes(types[t.tname]) != _strip_nodes(model):
            raise MapError(f"block {b.inst_name}: differs from another block of type '{t.tname}'")
        types.setdefault(t.tname, model)
        blocks.append({"name": b.inst_name, "type": t.tname, "base": base, "node": b})
    return {"name": top.inst_name, "version": version, "doc": top.get_property("desc") or "",
            "mmio_base": mmio_base, "block_size": block_size, "types": types, "blocks": blocks,
            "field_sets": {k: v["fields"] for k, v in field_sets.items()},
            "field_set_regs": {k: v["reg"] for k, v in field_sets.items()},
            "node": top}


__all__ = ["MapError", "RDLCompileError", "compile_rdl", "load", "ACCESS"]
