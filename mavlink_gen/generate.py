#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""MAVLink C++17 generator for kestrel (Python 3 standard library only).

Reads official-format MAVLink XML (following <include>s) and writes, into --out:
  Enums.hpp         one enum class per <enum>
  Messages.hpp      one struct per message, pack/unpack in wire order, field visitors
  MessageTable.hpp  constexpr (msgid, min_len, len, crc_extra, name) table with per-field metadata

Wire order and CRC_EXTRA follow the MAVLink reference generator: base fields sorted by element size,
descending, stable; extension fields after them in XML order and outside CRC_EXTRA.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

TYPES = {  # xml type -> (c++ type, size, FieldType enumerator)
    "uint8_t": ("uint8_t", 1, "kUint8"), "int8_t": ("int8_t", 1, "kInt8"),
    "char": ("char", 1, "kChar"),
    "uint16_t": ("uint16_t", 2, "kUint16"), "int16_t": ("int16_t", 2, "kInt16"),
    "uint32_t": ("uint32_t", 4, "kUint32"), "int32_t": ("int32_t", 4, "kInt32"),
    "float": ("float", 4, "kFloat"),
    "uint64_t": ("uint64_t", 8, "kUint64"), "int64_t": ("int64_t", 8, "kInt64"),
    "double": ("double", 8, "kDouble"),
}
MAVLINK_VERSION_TYPE = "uint8_t_mavlink_version"


class X25:
    """CRC-16/MCRF4XX, the MAVLink checksum (facts 4.2)."""

    def __init__(self):
        self.crc = 0xFFFF

    def accumulate(self, data):
        for b in data:
            tmp = (b ^ (self.crc & 0xFF)) & 0xFF
            tmp = (tmp ^ (tmp << 4)) & 0xFF
            self.crc = ((self.crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4)) & 0xFFFF

    def accumulate_str(self, text):
        self.accumulate(text.encode("ascii"))


class Field:
    def __init__(self, el, extension, version):
        raw_type = el.get("type")
        self.name = el.get("name")
        self.units = el.get("units", "")
        self.enum = el.get("enum", "")
        self.description = " ".join((el.text or "").split())
        self.extension = extension
        self.default = 0
        self.array_len = 0
        if raw_type == MAVLINK_VERSION_TYPE:
            raw_type = "uint8_t"
            self.default = version
        if "[" in raw_type:
            base, count = raw_type.split("[")
            raw_type = base
            self.array_len = int(count.rstrip("]"))
        if raw_type not in TYPES:
            raise SystemExit(f"generate.py: field {self.name}: unknown type {raw_type}")
        self.xml_type = raw_type
        self.cpp_type, self.elem_size, self.kind = TYPES[raw_type]
        self.offset = 0

    @property
    def wire_size(self):
        return self.elem_size * max(1, self.array_len)


class Message:
    def __init__(self, el, version):
        self.id = int(el.get("id"))
        self.name = el.get("name")
        desc = el.find("description")
        self.description = " ".join((desc.text or "").split()) if desc is not None else ""
        self.fields = []
        extension = False
        for child in el:
            if child.tag == "extensions":
                extension = True
            elif child.tag == "field":
                self.fields.append(Field(child, extension, version))
        base = [f for f in self.fields if not f.extension]
        ext = [f for f in self.fields if f.extension]
        # Python's sort is stable: equal element sizes keep XML order, as the reference generator does.
        self.wire_fields = sorted(base, key=lambda f: f.elem_size, reverse=True) + ext
        offset = 0
        for f in self.wire_fields:
            f.offset = offset
            offset += f.wire_size
        self.length = offset
        self.min_length = sum(f.wire_size for f in base)
        if self.length > 255:
            raise SystemExit(f"generate.py: {self.name} payload {self.length} > 255")
        self.crc_extra = self.compute_crc_extra()

    def compute_crc_extra(self):
        crc = X25()
        crc.accumulate_str(self.name + " ")
        for f in self.wire_fields:
            if f.extension:
                continue
            crc.accumulate_str(f.xml_type + " ")
            crc.accumulate_str(f.name + " ")
            if f.array_len:
                crc.accumulate([f.array_len])
        return ((crc.crc & 0xFF) ^ (crc.crc >> 8)) & 0xFF

    @property
    def struct_name(self):
        return pascal(self.name)


class Enum:
    def __init__(self, el):
        self.name = el.get("name")
        self.bitmask = el.get("bitmask") == "true"
        desc = el.find("description")
        self.description = " ".join((desc.text or "").split()) if desc is not None else ""
        self.entries = []
        for e in el.findall("entry"):
            d = e.find("description")
            text = " ".join((d.text or "").split()) if d is not None else ""
            self.entries.append((e.get("name"), int(e.get("value"), 0), text))


def pascal(upper_name):
    return "".join(p[:1].upper() + p[1:].lower() for p in upper_name.split("_") if p)


def load(path, seen, messages, enums, version_box):
    path = os.path.abspath(path)
    if path in seen:
        return
    seen.add(path)
    root = ET.parse(path).getroot()
    for inc in root.findall("include"):
        load(os.path.join(os.path.dirname(path), inc.text.strip()), seen, messages, enums, version_box)
    ver = root.find("version")
    if ver is not None:
        version_box[0] = int(ver.text)
    for el in root.findall("enums/enum"):
        enums.append(Enum(el))
    for el in root.findall("messages/message"):
        messages.append(Message(el, version_box[0]))


def common_prefix(names):
    parts = [n.split("_") for n in names]
    prefix = []
    for group in zip(*parts):
        if all(g == group[0] for g in group):
            prefix.append(group[0])
        else:
            break
    return prefix


def enum_entry_ident(enum, entry_name):
    # The entries' shared prefix (MAV_COMP_ID_ for MAV_COMPONENT); with one entry, what it shares
    # with the enum's own name.
    entries = [e[0] for e in enum.entries]
    prefix = common_prefix(entries if len(entries) > 1 else [enum.name] + entries)
    parts = entry_name.split("_")
    rest = parts[len(prefix):] or parts[-1:]
    return "k" + "".join(p[:1].upper() + p[1:].lower() for p in rest)


def enum_underlying(enum):
    top = max((v for _, v, _ in enum.entries), default=0)
    if top <= 0xFF:
        return "uint8_t"
    if top <= 0xFFFF:
        return "uint16_t"
    return "uint32_t"


def cstr(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


HEADER = "// SPDX-License-Identifier: MIT\n// Generated by mavlink_gen/generate.py from {src}; do not edit.\n"


def emit_enums(enums, src):
    out = [HEADER.format(src=src),
           "#pragma once\n#include <cstdint>\n#include <type_traits>\n\nnamespace mavlink_gen {\n"]
    for e in enums:
        kind = "bitmask" if e.bitmask else "values"
        out.append(f"\n// {e.name} ({kind}): {e.description}\n")
        out.append(f"enum class {pascal(e.name)} : {enum_underlying(e)} {{\n")
        for name, value, text in e.entries:
            out.append(f"    {enum_entry_ident(e, name)} = {value}u,  // {name}: {text}\n")
        out.append("};\n")
    out.append("\n// The wire value of an enum, for fields that carry it as a plain integer.\n")
    out.append("template <typename E>\nconstexpr std::underlying_type_t<E> raw(E e) noexcept {\n"
               "    return static_cast<std::underlying_type_t<E>>(e);\n}\n")
    out.append("\n}  // namespace mavlink_gen\n")
    return "".join(out)


def field_doc(f):
    bits = []
    if f.units:
        bits.append(f"[{f.units}]")
    bits.append(f.description)
    if f.enum:
        bits.append(f"(enum {f.enum})")
    if f.extension:
        bits.append("(extension)")
    return " ".join(b for b in bits if b)


def emit_struct(m):
    s = m.struct_name
    out = [f"\n// {m.name} (id {m.id}): {m.description}\n", f"struct {s} {{\n"]
    out.append(f"    static constexpr uint32_t kMsgId = {m.id}u;\n")
    out.append(f"    static constexpr uint8_t kMinLen = {m.min_length}u;\n")
    out.append(f"    static constexpr uint8_t kLen = {m.length}u;\n")
    out.append(f"    static constexpr uint8_t kCrcExtra = {m.crc_extra}u;\n")
    out.append(f"    static constexpr const char* kName = {cstr(m.name)};\n")
    for f in m.fields:
        dims = f"[{f.array_len}]" if f.array_len else ""
        init = "{}" if f.array_len else f"{f.default}"
        if f.cpp_type in ("float", "double") and not f.array_len:
            init = "0.0f" if f.cpp_type == "float" else "0.0"
        out.append(f"    {f.cpp_type} {f.name}{dims} = {init};  ///< {field_doc(f)}\n")
    out.append("};\n")
    out.append(f"\n// Writes all {m.length} payload bytes in wire order; returns {s}::kLen.\n")
    out.append(f"inline size_t pack(const {s}& m, uint8_t* out) noexcept {{\n")
    for f in m.wire_fields:
        out.append(f"    wire::put(out + {f.offset}, m.{f.name});\n")
    out.append(f"    return {s}::kLen;\n}}\n")
    out.append("\n// Reads a (possibly trimmed) payload; bytes beyond len count as zero.\n")
    out.append(f"inline void unpack(const uint8_t* payload, size_t len, {s}& m) noexcept {{\n")
    out.append(f"    uint8_t full[{s}::kLen] = {{}};\n")
    out.append(f"    std::memcpy(full, payload, len < sizeof(full) ? len : sizeof(full));\n")
    for f in m.wire_fields:
        out.append(f"    wire::get(full + {f.offset}, m.{f.name});\n")
    out.append("}\n")
    for const in ("", "const "):
        out.append(f"\ntemplate <typename V>\nvoid visitFields({const}{s}& m, V&& v) {{\n")
        for f in m.fields:
            out.append(f"    v({cstr(f.name)}, m.{f.name});\n")
        out.append("}\n")
    return "".join(out)


def emit_messages(messages, src):
    out = [HEADER.format(src=src),
           "#pragma once\n#include <cstddef>\n#include <cstdint>\n#include <cstring>\n\n",
           '#include "mavlink_gen/Wire.hpp"\n\nnamespace mavlink_gen {\n']
    for m in messages:
        out.append(emit_struct(m))
    out.append("\n// Calls f(T{}) once for every message type, in id order (tests, tools, fuzzing).\n")
    out.append("template <typename F>\nvoid forEachMessageType(F&& f) {\n")
    for m in messages:
        out.append(f"    f({m.struct_name}{{}});\n")
    out.append("}\n\n}  // namespace mavlink_gen\n")
    return "".join(out)


def emit_table(messages, src):
    out = [HEADER.format(src=src),
           "#pragma once\n#include <cstddef>\n#include <cstdint>\n\n",
           '#include "mavlink_gen/MessageInfo.hpp"\n\nnamespace mavlink_gen {\n']
    for m in messages:
        out.append(f"\ninline constexpr FieldInfo kFields{m.struct_name}[] = {{  // XML order\n")
        for f in m.fields:
            out.append(f"    {{{cstr(f.name)}, FieldType::{f.kind}, {f.array_len}u, {f.offset}u, "
                       f"{'true' if f.extension else 'false'}, {cstr(f.units)}, {cstr(f.enum)}}},\n")
        out.append("};\n")
    out.append("\n// Sorted by msgid for binary search.\ninline constexpr MessageInfo kMessageTable[] = {\n")
    for m in messages:
        out.append(f"    {{{m.id}u, {cstr(m.name)}, {m.min_length}u, {m.length}u, {m.crc_extra}u, "
                   f"kFields{m.struct_name}, {len(m.fields)}u}},\n")
    out.append("};\n")
    out.append(f"inline constexpr size_t kMessageCount = {len(messages)};\n")
    out.append("\n}  // namespace mavlink_gen\n")
    return "".join(out)


def write_file(path, text):
    # Write-then-rename, so an interrupted run never leaves a half header that looks up to date.
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="output folder")
    ap.add_argument("--print-crc", action="store_true", help="print name id len min_len crc_extra")
    ap.add_argument("xml", help="top-level dialect XML (includes are followed)")
    args = ap.parse_args()
    messages, enums = [], []
    load(args.xml, set(), messages, enums, [0])
    messages.sort(key=lambda m: m.id)
    ids = [m.id for m in messages]
    if len(set(ids)) != len(ids):
        raise SystemExit("generate.py: duplicate message id")
    defined = {e.name for e in enums}
    for m in messages:
        for f in m.fields:
            if f.enum and f.enum not in defined:
                raise SystemExit(f"generate.py: {m.name}.{f.name} uses enum {f.enum}, which no XML defines")
    if args.print_crc:
        for m in messages:
            print(m.name, m.id, m.length, m.min_length, m.crc_extra)
    os.makedirs(args.out, exist_ok=True)
    src = os.path.relpath(args.xml)
    write_file(os.path.join(args.out, "Enums.hpp"), emit_enums(enums, src))
    write_file(os.path.join(args.out, "Messages.hpp"), emit_messages(messages, src))
    write_file(os.path.join(args.out, "MessageTable.hpp"), emit_table(messages, src))
    return 0


if __name__ == "__main__":
    sys.exit(main())
