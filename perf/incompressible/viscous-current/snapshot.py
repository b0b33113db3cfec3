"""Reading the engine's VTU snapshots (appended raw arrays) for the scripts here."""
import re
import numpy as np


def read_vtu(path):
    """The arrays of one snapshot, by name (Points, type, pressure, velocity, ...)."""
    data = open(path, "rb").read()
    head = data[: data.index(b"<AppendedData")].decode()
    start = data.index(b"_", data.index(b"<AppendedData")) + 1
    types = {"UInt8": np.uint8, "Float64": np.float64, "Int32": np.int32, "Int64": np.int64}
    arrays = {}
    for m in re.finditer(r'<DataArray type="(\w+)" Name="(\w+)" NumberOfComponents="(\d+)"'
                         r' format="appended" offset="(\d+)"', head):
        kind, name, parts, offset = m.groups()
        at = start + int(offset)
        size = int(np.frombuffer(data[at:at + 8], np.uint64)[0])
        a = np.frombuffer(data[at + 8:at + 8 + size], types[kind])
        arrays[name] = a.reshape(-1, int(parts)) if int(parts) > 1 else a
    return arrays


def nearest(run, t):
    """(time, arrays) of the run directory's snapshot nearest t."""
    pvd = open(f"{run}/snapshots.pvd").read()
    snaps = [(float(s), f) for s, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd)]
    time, name = min(snaps, key=lambda s: abs(s[0] - t))
    return time, read_vtu(f"{run}/{name}")


def key(run, name):
    """A number from the run's config.toml."""
    config = open(f"{run}/config.toml").read()
    return float(re.search(rf"^{name} = ([^\s#]+)", config, re.M).group(1))
