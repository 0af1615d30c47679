#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper-000 workflow on labeled PSB models: first query, one correction, segments.

For every shared PSB model of the chosen categories (Kalogerakis 2010 part labels):
instances = connected components (across shared edges, >= 20 faces) of the category's parts
(Hand: finger1-finger4, thumb faces left out of every IoU; Octopus, Ant, FourLeg: leg; Teddy:
hand and leg; Human: hand); truth = their union. Then, with the signature and the method given:
1. first query: every face of one instance (the middle one by size, largest first) labeled
   similar, nothing dissimilar; face IoU of the `Similar` cell array with the truth;
2. one correction: the largest connected component of false-positive faces added as
   dissimilar; IoU again (a violation when it drops by more than 0.02);
3. segmentation (vtkMinCutSegmentation) with the labels of 1 and of 2: an instance is
   recovered when the segment that overlaps it best has face IoU >= 0.5 with it.
Signatures are computed with the filters' defaults and cached (--cache). Prints a Markdown
table per signature and method (median, min, per-model rows); --csv writes the rows.

    PYTHONPATH=build/release/lib/python3/dist-packages /usr/bin/python3 \\
      Testing/Benchmarks/psb_workflow.py [--signature SSDS,HKS] [--method multiscale,paper] \\
      [--categories Hand,Octopus,Ant,FourLeg,Teddy,Human] [--data ../shared/data] \\
      [--cache build/release/psb-cache] [--models 181,182] [--csv rows.csv] [--rows] \\
      [--no-split] [--quantile Q]

Exits 0 with a message when the shared data are absent (a benchmark, not a test).
"""
import argparse
import csv
import os
import statistics
import sys
import time

import numpy as np
import selfsim
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

PARTS = {
    "Hand": (["finger1", "finger2", "finger3", "finger4"], ["thumb"]),
    "Octopus": (["leg"], []),
    "Ant": (["leg"], []),
    "FourLeg": (["leg"], []),
    "Teddy": (["hand", "leg"], []),
    "Human": (["hand"], []),
}
MINIMUM_INSTANCE = 20
METHODS = {"paper": 0, "multiscale": 1}


def read_labels(path):
    labels = {}
    lines = [line.strip() for line in open(path)]
    name = None
    for line in lines:
        if not line:
            continue
        if line[0].isdigit():
            labels.setdefault(name, []).extend(int(x) - 1 for x in line.split())
        else:
            name = line
    return labels


def face_adjacency(tri):
    """Sparse face adjacency across shared edges."""
    f = len(tri)
    edges = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    edges.sort(axis=1)
    faces = np.tile(np.arange(f), 3)
    key = edges[:, 0].astype(np.int64) * (tri.max() + 1) + edges[:, 1]
    order = np.argsort(key, kind="stable")
    key, faces = key[order], faces[order]
    same = np.nonzero(key[1:] == key[:-1])[0]
    a, b = faces[same], faces[same + 1]
    return coo_matrix((np.ones(len(a)), (a, b)), shape=(f, f)).tocsr()


def components(adjacency, mask):
    """Connected components of the masked faces: a list of face-index arrays, largest first."""
    idx = np.nonzero(mask)[0]
    if len(idx) == 0:
        return []
    sub = adjacency[idx][:, idx]
    count, comp = connected_components(sub, directed=False)
    pieces = [idx[comp == c] for c in range(count)]
    pieces.sort(key=lambda p: (-len(p), p[0]))
    return pieces


def iou(a, b, keep):
    a, b = a & keep, b & keep
    union = (a | b).sum()
    return float((a & b).sum()) / union if union else 1.0


def signature_mesh(data, cache, model, name):
    path = os.path.join(cache, f"{model}_{name}.vtp")
    if os.path.exists(path):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput(), 0.0
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(os.path.join(data, "psb", "off", f"{model}.off"))
    signature = selfsim.vtkSmoothShapeDiameterSignature() if name == "SSDS" else (
        selfsim.vtkHeatKernelSignature() if name == "HKS" else selfsim.vtkWaveKernelSignature())
    signature.SetInputConnection(reader.GetOutputPort())
    start = time.perf_counter()
    signature.Update()
    seconds = time.perf_counter() - start
    out = signature.GetOutput()
    os.makedirs(cache, exist_ok=True)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path + ".tmp")
    writer.SetInputData(out)
    writer.SetDataModeToBinary()
    writer.Write()
    os.replace(path + ".tmp", path)
    return out, seconds


def run_model(data, cache, category, model, name, method, split=True, quantile=0.0):
    labels = read_labels(os.path.join(data, "psb", "labels_kalogerakis2010", category,
                                      f"{model}_labels.txt"))
    mesh, signature_seconds = signature_mesh(data, cache, model, name)
    tri = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    f = len(tri)
    parts, excluded = PARTS[category]
    part_mask = np.zeros(f, bool)
    for part in parts:
        part_mask[labels.get(part, [])] = True
    keep = np.ones(f, bool)
    for part in excluded:
        keep[labels.get(part, [])] = False
    adjacency = face_adjacency(tri)
    instances = [p for p in components(adjacency, part_mask) if len(p) >= MINIMUM_INSTANCE]
    if len(instances) < 2:
        return None
    truth = np.zeros(f, bool)
    for p in instances:
        truth[p] = True
    queried = instances[len(instances) // 2]

    label = np.zeros(f, np.int32)
    label[queried] = 1
    array = numpy_to_vtk(label, deep=1)
    array.SetName("Label")
    mesh.GetCellData().AddArray(array)
    similarity = selfsim.vtkSimilarityMap()
    similarity.SetInputData(mesh)
    similarity.SetSignatureArrayName(name)
    similarity.SetMethod(METHODS[method])
    similarity.SetIntervalQuantile(quantile)
    segmentation = selfsim.vtkMinCutSegmentation()
    segmentation.SetInputConnection(similarity.GetOutputPort())
    segmentation.SetSplitInstances(split)

    def query():
        start = time.perf_counter()
        similarity.Update()
        map_seconds = time.perf_counter() - start
        similar = vtk_to_numpy(similarity.GetOutput().GetCellData().GetArray("Similar")) > 0
        start = time.perf_counter()
        segmentation.Update()
        segment_seconds = time.perf_counter() - start
        segment = vtk_to_numpy(segmentation.GetOutput().GetCellData().GetArray("SegmentId"))
        recovered = 0
        for p in instances:
            inst = np.zeros(f, bool)
            inst[p] = True
            best = 0.0
            for s in np.unique(segment[p]):
                if s >= 0:
                    best = max(best, iou(segment == s, inst, keep))
            recovered += best >= 0.5
        return similar, iou(similar, truth, keep), recovered, map_seconds, segment_seconds

    similar1, iou1, rec1, map1, seg1 = query()
    false_positive = similar1 & ~truth & keep
    pieces = components(adjacency, false_positive)
    if pieces:
        label[pieces[0]] = 2
        array = numpy_to_vtk(label, deep=1)
        array.SetName("Label")
        mesh.GetCellData().AddArray(array)
        similar2, iou2, rec2, map2, seg2 = query()
    else:
        iou2, rec2, map2, seg2 = iou1, rec1, map1, seg1
    return {
        "category": category, "model": model, "signature": name, "method": method,
        "faces": f, "instances": len(instances), "iou_first": iou1, "iou_corrected": iou2,
        "recovered_first": rec1, "recovered_corrected": rec2,
        "corrected_faces": len(pieces[0]) if pieces else 0,
        "signature_seconds": signature_seconds, "map_seconds": max(map1, map2),
        "segment_seconds": max(seg1, seg2),
    }


def summary(rows, out):
    by_category = {}
    for row in rows:
        by_category.setdefault(row["category"], []).append(row)
    out.write("| category | models | first query IoU: median (min) | after one correction | "
              "corrections that lowered IoU > 0.02 | instances recovered: first / corrected |\n")
    out.write("|---|---:|---:|---:|---:|---:|\n")
    for category, items in by_category.items():
        first = [r["iou_first"] for r in items]
        second = [r["iou_corrected"] for r in items]
        worse = sum(r["iou_corrected"] < r["iou_first"] - 0.02 for r in items)
        total = sum(r["instances"] for r in items)
        rec1 = sum(r["recovered_first"] for r in items)
        rec2 = sum(r["recovered_corrected"] for r in items)
        out.write(f"| {category} | {len(items)} | {statistics.median(first):.2f} "
                  f"({min(first):.2f}) | {statistics.median(second):.2f} ({min(second):.2f}) | "
                  f"{worse} | {rec1}/{total} ({100 * rec1 / total:.0f}%) / {rec2}/{total} "
                  f"({100 * rec2 / total:.0f}%) |\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.normpath(os.path.join(here, "..", ".."))
    parser.add_argument("--data", default=os.path.normpath(os.path.join(root, "..", "shared",
                                                                        "data")))
    parser.add_argument("--cache", default=os.path.join(root, "build", "release", "psb-cache"))
    parser.add_argument("--signature", default="SSDS,HKS")
    parser.add_argument("--method", default="multiscale,paper")
    parser.add_argument("--categories", default=",".join(PARTS))
    parser.add_argument("--models", default="", help="only these model ids (comma separated)")
    parser.add_argument("--csv", default="")
    parser.add_argument("--rows", action="store_true", help="print the per-model rows")
    parser.add_argument("--quantile", type=float, default=0.0,
                        help="vtkSimilarityMap IntervalQuantile (multi-scale method)")
    parser.add_argument("--no-split", action="store_true",
                        help="segments without the instance split (the state before it)")
    args = parser.parse_args()
    label_root = os.path.join(args.data, "psb", "labels_kalogerakis2010")
    if not os.path.isdir(label_root):
        print(f"psb_workflow: no shared PSB data at {args.data}; nothing measured")
        return 0
    only = set(args.models.split(",")) if args.models else None
    rows = []
    start = time.perf_counter()
    for name in args.signature.split(","):
        for method in args.method.split(","):
            current = []
            for category in args.categories.split(","):
                files = sorted(os.listdir(os.path.join(label_root, category)),
                               key=lambda s: int(s.split("_")[0]))
                for file in files:
                    model = file.split("_")[0]
                    if only and model not in only:
                        continue
                    row = run_model(args.data, args.cache, category, model, name, method,
                                    not args.no_split, args.quantile)
                    if row is None:
                        print(f"  {category} {model}: fewer than 2 instances, skipped",
                              file=sys.stderr)
                        continue
                    current.append(row)
                    if args.rows:
                        print(f"  {name} {method} {category} {model}: IoU {row['iou_first']:.3f}"
                              f" -> {row['iou_corrected']:.3f}, recovered "
                              f"{row['recovered_first']}/{row['instances']} -> "
                              f"{row['recovered_corrected']}/{row['instances']}", flush=True)
            print(f"\n### {name}, method {method}"
                  f"{', no instance split' if args.no_split else ''}\n")
            summary(current, sys.stdout)
            rows.extend(current)
    print(f"\n{len(rows)} runs in {time.perf_counter() - start:.0f} s")
    if args.csv:
        with open(args.csv, "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
