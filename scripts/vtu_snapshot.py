"""Reads the engine's particle snapshots (docs/user-guide.md, "Outputs": snapshots/*.vtu,
snapshots.pvd): VTK XML unstructured grids in the one encoding engine/io/vtu_writer writes,
binary appended raw with UInt64 size headers, little endian."""
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

DTYPES = {"UInt8": "<u1", "Int32": "<i4", "Int64": "<i8", "Float32": "<f4", "Float64": "<f8"}
VTK_POLY_LINE = 4
MARKER = b'<AppendedData encoding="raw">'


class Snapshot:
    """points (N x 3), point data by name (N or N x 3), and the polylines (the fibres) as
    arrays of point indices."""

    def __init__(self, points, point_data, polylines):
        self.points = points
        self.point_data = point_data
        self.polylines = polylines


def snapshot_times(run_dir):
    """[(time_s, path)] of a run's snapshots, in the order of its snapshots.pvd."""
    run_dir = Path(run_dir)
    root = ET.parse(run_dir / "snapshots.pvd").getroot()
    return [(float(d.get("timestep")), run_dir / d.get("file")) for d in root.iter("DataSet")]


def nearest_snapshot(run_dir, t):
    """(time_s, Snapshot) of the run's snapshot nearest t."""
    time, path = min(snapshot_times(run_dir), key=lambda s: abs(s[0] - t))
    return time, read_snapshot(path)


def read_snapshot(path):
    data = Path(path).read_bytes()
    start = data.find(MARKER)
    if start < 0:
        raise ValueError(f"{path}: no raw appended data (not written by ecc_engine?)")
    head = data[:start].decode()
    if 'header_type="UInt64"' not in head or 'byte_order="LittleEndian"' not in head:
        raise ValueError(f"{path}: expected UInt64 headers, little endian")
    body = data.index(b"_", start + len(MARKER)) + 1  # the appended block starts after "_"
    count = int(re.search(r'NumberOfPoints="(\d+)"', head).group(1))

    def array(attributes):
        name = re.search(r'Name="([^"]+)"', attributes).group(1)
        dtype = np.dtype(DTYPES[re.search(r'type="(\w+)"', attributes).group(1)])
        components = int(re.search(r'NumberOfComponents="(\d+)"', attributes).group(1))
        offset = body + int(re.search(r'offset="(\d+)"', attributes).group(1))
        size = int(np.frombuffer(data, "<u8", 1, offset)[0])
        values = np.frombuffer(data, dtype, size // dtype.itemsize, offset + 8)
        return name, values.reshape(-1, components) if components > 1 else values

    arrays = dict(array(a) for a in re.findall(r"<DataArray([^>]*)/>", head))
    points = arrays.pop("Points")
    if len(points) != count:
        raise ValueError(f"{path}: {len(points)} points where the header says {count}")
    ends = arrays.pop("offsets")
    starts = np.concatenate(([0], ends[:-1]))
    connectivity = arrays.pop("connectivity")
    types = arrays.pop("types")
    polylines = [connectivity[s:e] for s, e, t in zip(starts, ends, types) if t == VTK_POLY_LINE]
    return Snapshot(points, arrays, polylines)
