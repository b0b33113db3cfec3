#!/usr/bin/env python3
"""Independent reader for the engine's .vtu snapshots (standard library only).

Reads a VTK XML UnstructuredGrid file with one Piece, binary appended raw encoding,
UInt64 size headers, little endian, and prints as JSON the declared NumberOfPoints and
NumberOfCells and, for every DataArray, its section, name, type, number of components
and values. Floats are printed by json, that is with repr: the shortest text that reads
back as the same double, so a C++ test can compare values bit for bit.

Usage: read_vtu.py FILE.vtu
"""
import json
import struct
import sys
import xml.etree.ElementTree as ET

STRUCT_CODES = {
    "Int8": "b", "UInt8": "B", "Int16": "h", "UInt16": "H", "Int32": "i", "UInt32": "I",
    "Int64": "q", "UInt64": "Q", "Float32": "f", "Float64": "d",
}


def fail(message):
    sys.exit(f"read_vtu.py: {message}")


def read(path):
    with open(path, "rb") as f:
        data = f.read()

    # The XML part ends where the appended block begins; close the root element to parse it.
    appended_tag = data.find(b"<AppendedData")
    if appended_tag < 0:
        fail("no <AppendedData> element")
    root = ET.fromstring(data[:appended_tag].decode("utf-8") + "</VTKFile>")
    if root.tag != "VTKFile" or root.get("type") != "UnstructuredGrid":
        fail("not a VTKFile of type UnstructuredGrid")
    if root.get("header_type") != "UInt64" or root.get("byte_order") != "LittleEndian":
        fail("expected header_type UInt64 and byte_order LittleEndian")

    tag_end = data.index(b">", appended_tag)
    appended_attributes = ET.fromstring(data[appended_tag:tag_end].decode("utf-8") + "/>")
    if appended_attributes.get("encoding") != "raw":
        fail("expected encoding raw")
    marker = data.index(b"_", tag_end)
    if data[tag_end + 1:marker].strip():
        fail("unexpected bytes before the '_' marker")
    base = marker + 1

    pieces = root.findall("./UnstructuredGrid/Piece")
    if len(pieces) != 1:
        fail(f"expected one Piece, found {len(pieces)}")
    piece = pieces[0]

    arrays = []
    block_end = base
    for section in piece:
        for array in section.findall("DataArray"):
            if array.get("format") != "appended":
                fail(f"array {array.get('Name')} is not appended")
            type_name = array.get("type")
            code = STRUCT_CODES[type_name]
            item = struct.calcsize("<" + code)
            start = base + int(array.get("offset"))
            (size,) = struct.unpack_from("<Q", data, start)
            if size % item or start + 8 + size > len(data):
                fail(f"array {array.get('Name')}: bad block size {size}")
            count = size // item
            components = int(array.get("NumberOfComponents", "1"))
            if count % components:
                fail(f"array {array.get('Name')}: {count} values for {components} components")
            values = list(struct.unpack_from(f"<{count}{code}", data, start + 8))
            block_end = max(block_end, start + 8 + size)
            arrays.append({
                "section": section.tag,
                "name": array.get("Name"),
                "type": type_name,
                "components": components,
                "values": values,
            })

    if not data[block_end:].lstrip().startswith(b"</AppendedData>"):
        fail("the appended block is not followed by </AppendedData>")

    return {
        "NumberOfPoints": int(piece.get("NumberOfPoints")),
        "NumberOfCells": int(piece.get("NumberOfCells")),
        "arrays": arrays,
    }


def main():
    if len(sys.argv) != 2:
        fail("usage: read_vtu.py FILE.vtu")
    print(json.dumps(read(sys.argv[1]), allow_nan=False))


if __name__ == "__main__":
    main()
