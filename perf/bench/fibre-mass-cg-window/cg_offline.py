#!/usr/bin/python3
"""Offline model of one implicit viscous solve (engine/solver/viscous_system.hpp) from a
vfunnel snapshot: the pair-form matrix A = M + tau L without the wall friction, solved
for one velocity component from rest (no warm start) by SciPy's CG to 1e-6, Jacobi
against a block Jacobi that inverts each fibre's chain block exactly.

usage: cg_offline.py SNAPSHOT.vtu TAU [mortar|own_volume|no_fibres]"""
import re
import sys

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spl
from scipy.spatial import cKDTree


def read_vtu(path):  # the engine's appended raw VTU (engine/io/vtu_writer)
    raw = open(path, "rb").read()
    start = raw.index(b'<AppendedData encoding="raw">')
    data = raw.index(b"_", start) + 1
    types = {"UInt8": np.uint8, "Float64": np.float64, "Int32": np.int32, "Int64": np.int64}
    out = {}
    pattern = (r'<DataArray type="(\w+)" Name="(\w+)" NumberOfComponents="(\d+)" '
               r'format="appended" offset="(\d+)"')
    for kind, name, comps, offset in re.findall(pattern, raw[:start].decode()):
        at = data + int(offset)
        size = int(np.frombuffer(raw[at:at + 8], np.uint64)[0])
        array = np.frombuffer(raw[at + 8:at + 8 + size], types[kind])
        out[name] = array.reshape(-1, int(comps)) if int(comps) > 1 else array
    return out


snapshot, tau = read_vtu(sys.argv[1]), float(sys.argv[2])
mode = sys.argv[3] if len(sys.argv) > 3 else "mortar"
kind_all = snapshot["type"]
keep = kind_all == 0 if mode == "no_fibres" else kind_all != 2  # 0 mortar, 1 fibre, 2 wall
x, rho, mu = snapshot["Points"][keep], snapshot["density"][keep], snapshot["mu_eff"][keep]
kind, fibre, vz = kind_all[keep], snapshot["fibre_id"][keep], snapshot["velocity"][keep][:, 2]

dx, rho0 = 0.004, 2065.0
h, eta2 = 1.5 * dx, 0.01 * (1.5 * dx) ** 2
mass = np.full(len(x), rho0 * dx**3)
if mode == "own_volume":  # rho0 times a link's share of the 39 um fibre
    mass[kind == 1] = rho0 * np.pi * (39e-6 / 2) ** 2 * 0.002

a, b = cKDTree(x).query_pairs(2 * h, output_type="ndarray").T
r = np.linalg.norm(x[a] - x[b], axis=1)
q = r / h
dw_dq = np.where(q < 1, -3 * q + 2.25 * q * q, -0.75 * (2 - q) ** 2)
F = dw_dq / (np.pi * h**3) / h / r  # grad W = F r, cubic spline in 3D
g = -4 * mu[a] * mu[b] * F * r * r / ((mu[a] + mu[b]) * rho[a] * rho[b] * (r * r + eta2))
w = tau * mass[a] * mass[b] * g
n = len(x)
off = sp.coo_matrix((np.r_[-w, -w], (np.r_[a, b], np.r_[b, a])), shape=(n, n)).tocsr()
diagonal = mass - np.asarray(off.sum(axis=1)).ravel()
A = (off + sp.diags(diagonal)).tocsr()
stiffness = diagonal / mass - 1
print(f"{mode}: {n} particles ({(kind == 1).sum()} fibre), {len(a)} pairs; tau L_aa/m_a "
      f"largest {stiffness.max():.1f}, median mortar {np.median(stiffness[kind == 0]):.1f}")


def iterations(preconditioner):
    count = [0]
    spl.cg(A, mass * vz, tol=1e-6, M=preconditioner, maxiter=5000,
           callback=lambda _: count.__setitem__(0, count[0] + 1))
    return count[0]


print(f"  Jacobi: {iterations(sp.diags(1 / diagonal))} iterations")
if (kind == 1).any():
    single = np.where(kind != 1)[0]
    rows, cols, values = [single], [single], [1 / diagonal[single]]
    for chain in np.unique(fibre[kind == 1]):
        idx = np.where((kind == 1) & (fibre == chain))[0]
        I, J = np.meshgrid(idx, idx, indexing="ij")
        rows.append(I.ravel())
        cols.append(J.ravel())
        values.append(np.linalg.inv(A[idx][:, idx].toarray()).ravel())
    blocks = sp.coo_matrix((np.concatenate(values), (np.concatenate(rows),
                                                      np.concatenate(cols))), shape=(n, n))
    print(f"  fibre-chain block Jacobi: {iterations(blocks.tocsr())} iterations")
