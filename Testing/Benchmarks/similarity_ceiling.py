#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""How far can a similarity map get on a PSB mesh? The best IoU over all scales.

For the PSB hand 181 (finger1 similar, thumb dissimilar, truth finger1-4) or cow 381 (one leg
similar, neck dissimilar, truth all legs), computes the signature like the tests do, then, at
every scale sample, the interval [min, max] of the similar vertices and the IoU of the vertices
inside it (dissimilar ones excluded, no exception map) with the truth. The exception map only
removes vertices, so an interval whose best IoU is low cannot be rescued by it. Also prints
the objective per scale and vtkSimilarityMap's own result.

    PYTHONPATH=build/release/lib/python3/dist-packages \\
    /usr/bin/python3 Testing/Benchmarks/similarity_ceiling.py hand|cow SSDS|HKS [SHARED_DATA]
"""
import collections
import sys

import numpy as np
import selfsim
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList


def id_list(cells):
    ids = vtkIdList()
    for c in cells:
        ids.InsertNextId(int(c))
    return ids


def one_piece(tri, cells):
    """The connected piece (through shared points) of cells holding the first one."""
    by_point = collections.defaultdict(list)
    for c in cells:
        for v in tri[c]:
            by_point[v].append(c)
    seen, stack = {cells[0]}, [cells[0]]
    while stack:
        for v in tri[stack.pop()]:
            for d in by_point[v]:
                if d not in seen:
                    seen.add(d)
                    stack.append(d)
    return sorted(seen)


def pair_sum(x):
    x = np.sort(x)
    k = len(x)
    return float(np.sum((2 * np.arange(k) - k + 1) * x))


def main():
    which, name = sys.argv[1], sys.argv[2]
    root = (sys.argv[3] if len(sys.argv) > 3 else "../shared/data") + "/psb/"
    mesh_id, category = ("181", "Hand") if which == "hand" else ("381", "FourLeg")
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(root + "off/" + mesh_id + ".off")
    reader.Update()
    mesh = reader.GetOutput()
    labels = {}
    lines = open(root + "labels_kalogerakis2010/" + category + "/" + mesh_id + "_labels.txt").read()
    lines = lines.split("\n")
    for i in range(0, len(lines) - 1, 2):
        if lines[i].strip():
            labels.setdefault(lines[i].strip(), []).extend(int(x) - 1 for x in lines[i + 1].split())
    if name == "SSDS":
        signature = selfsim.vtkSmoothShapeDiameterSignature()
        signature.GetShapeDiameterFunction().SetNumberOfRays(64)
        signature.SetNumberOfScales(30)
    else:
        signature = selfsim.vtkHeatKernelSignature()
    signature.SetInputData(mesh)
    signature.Update()
    out = signature.GetOutput()
    values = vtk_to_numpy(out.GetPointData().GetArray(name))
    tri = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    if which == "hand":
        similar_cells, dissimilar_cells = labels["finger1"], labels["thumb"]
        truth_cells = sum((labels[f] for f in ("finger1", "finger2", "finger3", "finger4")), [])
    else:
        similar_cells, dissimilar_cells = one_piece(tri, labels["leg"]), labels["neck"]
        truth_cells = labels["leg"]
    similar = np.unique(tri[similar_cells].ravel())
    dissimilar = np.setdiff1d(np.unique(tri[dissimilar_cells].ravel()), similar)
    truth = np.zeros(len(values), bool)
    truth[np.unique(tri[truth_cells].ravel())] = True
    unit = np.median(np.abs(values - np.median(values)))
    best = (0.0, -1)
    for t in range(values.shape[1]):
        s = values[:, t] / unit
        low, high = s[similar].min(), s[similar].max()
        inside = (s >= low) & (s <= high)
        inside[dissimilar] = False
        iou = (inside & truth).sum() / max(1, (inside | truth).sum())
        cross = np.abs(s[similar][:, None] - s[dissimilar][None, :]).sum()
        objective = (1 + pair_sum(s[similar]) + pair_sum(s[dissimilar])) / (1 + cross)
        print(f"scale {t:2d}: E {objective:.4f}  IoU {iou:.3f}  inside {inside.mean():.3f}")
        best = max(best, (iou, t))
    similarity = selfsim.vtkSimilarityMap()
    similarity.SetInputData(out)
    similarity.SetSignatureArrayName(name)
    similarity.GetModel().AddRegion(id_list(similar_cells), 1)
    similarity.GetModel().AddRegion(id_list(dissimilar_cells), 2)
    similarity.Update()
    result = vtk_to_numpy(similarity.GetOutput().GetPointData().GetArray("Similar")) > 0.5
    print(f"{name} {which}: best IoU over scales {best[0]:.3f} (scale {best[1]}); "
          f"vtkSimilarityMap IoU {(result & truth).sum() / (result | truth).sum():.3f}")


if __name__ == "__main__":
    main()
