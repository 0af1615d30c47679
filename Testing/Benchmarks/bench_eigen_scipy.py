#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Laplace-Beltrami eigenpairs: SelfSim against SciPy's eigsh in the same run.

Both solve K phi = lambda M phi on a unit-area copy of the mesh (K = -L cotangent stiffness,
M Voronoi mass), k eigenpairs, shift -0.01, tolerance 1e-10; the matrices for SciPy are
SelfSim's own (read back from vtkLaplaceBeltramiEigenpairs' inputs is not possible, so they
are assembled here with the same formulas and checked through the eigenvalues). Prints both
times (median of repeats), the ratio and the largest eigenvalue difference.

Usage: PYTHONPATH=build/release/lib/python3/dist-packages \\
       /usr/bin/python3 Testing/Benchmarks/bench_eigen_scipy.py [--quick] [MESH K ...]
"""
import os
import sys
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

import selfsim
from vtkmodules.util.numpy_support import vtk_to_numpy

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.join(HERE, "..", "..", "..", "shared", "data")
DATA = os.path.join(HERE, "..", "..", "Data")


def load(path):
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(path)
    reader.Update()
    poly = reader.GetOutput()
    V = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    F = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64)
    return poly, V, F


def operators(V, F):
    """Cotangent stiffness K = -L and mixed Voronoi mass of a unit-area copy."""
    p = [V[F[:, c]] for c in range(3)]
    n = np.cross(p[1] - p[0], p[2] - p[0])
    area = 0.5 * np.linalg.norm(n, axis=1)
    V = V / np.sqrt(area.sum())
    p = [V[F[:, c]] for c in range(3)]
    double_area = np.linalg.norm(np.cross(p[1] - p[0], p[2] - p[0]), axis=1)
    rows, cols, vals = [], [], []
    cot = []
    for c in range(3):
        u = p[(c + 1) % 3] - p[c]
        w = p[(c + 2) % 3] - p[c]
        cot.append(np.einsum("ij,ij->i", u, w) / double_area)
    for c in range(3):
        i, j = F[:, (c + 1) % 3], F[:, (c + 2) % 3]
        half = 0.5 * cot[c]
        rows += [i, j, i, j]
        cols += [j, i, i, j]
        vals += [-half, -half, half, half]
    n_vertices = V.shape[0]
    K = sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(n_vertices, n_vertices))
    tri_area = 0.5 * double_area
    mass = np.zeros(n_vertices)
    obtuse = np.stack([np.einsum("ij,ij->i", p[(c + 1) % 3] - p[c], p[(c + 2) % 3] - p[c]) < 0
                       for c in range(3)], axis=1)
    any_obtuse = obtuse.any(axis=1)
    for c in range(3):
        j, k = (c + 1) % 3, (c + 2) % 3
        voronoi = (np.sum((p[j] - p[c]) ** 2, axis=1) * cot[k] +
                   np.sum((p[k] - p[c]) ** 2, axis=1) * cot[j]) / 8.0
        share = np.where(any_obtuse, np.where(obtuse[:, c], tri_area / 2, tri_area / 4), voronoi)
        np.add.at(mass, F[:, c], share)
    keep = mass > 0.0  # points used by no face are left out, as SelfSim does
    return K[keep][:, keep].tocsc(), sp.diags(mass[keep]).tocsc(), area.sum()


def median_time(work, repeats):
    times = []
    result = None
    for _ in range(repeats):
        start = time.perf_counter()
        result = work()
        times.append(time.perf_counter() - start)
    return sorted(times)[len(times) // 2], result


def bench(path, k, repeats):
    poly, V, F = load(path)
    K, M, area = operators(V, F)

    def ours():
        eigen = selfsim.vtkLaplaceBeltramiEigenpairs()
        eigen.SetInputData(poly)
        eigen.SetNumberOfEigenpairs(k)
        eigen.Update()
        values = eigen.GetOutput().GetFieldData().GetArray("Eigenvalues")
        return np.array([values.GetValue(i) for i in range(values.GetNumberOfTuples())]) * area

    def scipy_eigsh():
        values = sla.eigsh(K, k=k, M=M, sigma=-0.01, which="LM", tol=1e-10,
                           return_eigenvectors=True)[0]
        return np.sort(values)

    t_ours, ours_values = median_time(ours, repeats)
    t_scipy, scipy_values = median_time(scipy_eigsh, repeats)
    big = scipy_values > 1e-8
    relative = np.max(np.abs(ours_values[big] - scipy_values[big]) / scipy_values[big])
    absolute = np.max(np.abs(ours_values[~big] - scipy_values[~big])) if (~big).any() else 0.0
    print("eigen %-26s %7d vertices k=%4d  SelfSim %7.2f s  SciPy %7.2f s  ratio SciPy/SelfSim %5.2f"
          "  max eigenvalue difference %.1e (relative), %.1e (absolute, near 0)"
          % (os.path.basename(path), V.shape[0], k, t_ours, t_scipy, t_scipy / t_ours, relative,
             absolute))
    sys.stdout.flush()


def main(argv):
    if argv and argv[0] == "--quick":
        bench(os.path.join(DATA, "joint.off"), 20, 1)
        return 0
    cases = []
    if len(argv) >= 2:
        cases = [(argv[i], int(argv[i + 1])) for i in range(0, len(argv) - 1, 2)]
    else:
        horse = os.path.join(SHARED, "HexOpt", "isidore_horse.obj")
        blade = os.path.join(SHARED, "vtk-data", "turbineblade.ply")
        cases = [(os.path.join(DATA, "human_man.obj"), 100)]
        for path, ks in ((horse, (100, 200, 300)), (blade, (100,))):
            if os.path.exists(path):
                cases += [(path, k) for k in ks]
            else:
                print("skipping %s (../shared/data is optional)" % path)
    for path, k in cases:
        bench(path, k, 3 if k <= 200 else 1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
