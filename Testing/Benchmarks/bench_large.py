#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Large meshes: time and peak memory of each `selfsim` step on subdivided shared meshes.

The mesh is ../shared/data/common-3d-test-models/igea.ply (268,686 faces, closed, genus 0)
subdivided 1-to-4 at edge midpoints LEVELS times (vtkLinearSubdivisionFilter: 1.07M faces at
level 1, 4.30M at level 2). Each step is its own process: `info`, `sdf`, `ssds`, `hks
--eigenpairs 100`, `similar` and `segment` (both from the SSDS mesh, with a similar and a
dissimilar patch of cells). For every step the script prints the wall time, the peak resident
memory of the process (GNU time, Debian package `time`) and that peak per vertex, as a Markdown
table row. The meshes and outputs stay in the work folder (about 5 GB at level 2).

Skips without the shared data. Needs about 20 GiB at level 2 (SSDS is the largest step).

Usage: /usr/bin/python3 Testing/Benchmarks/bench_large.py SELFSIM [--levels 1 2]
       [--work DIR] [--steps info sdf ssds hks similar segment]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.join(HERE, "..", "..", "..", "shared", "data", "common-3d-test-models",
                      "igea.ply")
STEPS = ["info", "sdf", "ssds", "hks", "similar", "segment"]

parser = argparse.ArgumentParser()
parser.add_argument("selfsim")
parser.add_argument("--levels", type=int, nargs="+", default=[1, 2])
parser.add_argument("--work", default=None)
parser.add_argument("--steps", nargs="+", default=STEPS, choices=STEPS)
args = parser.parse_args()
if not os.path.isfile(SOURCE):
    print("skipped: %s is not there" % SOURCE)
    sys.exit(0)

import numpy  # noqa: E402  (only needed when the data is there)
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk  # noqa: E402
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

work = args.work or tempfile.mkdtemp(prefix="selfsim-bench-large-")
os.makedirs(work, exist_ok=True)


def read_igea():
    """igea.ply stores its faces as one PLY `tristrips` element (-1 restarts a strip), which
    neither VTK's PLY reader nor SelfSim's reads: decoded here."""
    with open(SOURCE, "rb") as source:
        header = b""
        while not header.endswith(b"end_header\n"):
            header += source.readline()
        data = source.read()
    vertices = int(re.search(rb"element vertex (\d+)", header).group(1))
    points = numpy.frombuffer(data, dtype="<f4", count=3 * vertices).reshape(-1, 3)
    offset = 12 * vertices
    count = int(numpy.frombuffer(data, dtype="<i4", count=1, offset=offset)[0])
    strip = numpy.frombuffer(data, dtype="<i4", count=count, offset=offset + 4)
    triangles = []
    for piece in numpy.split(strip, numpy.nonzero(strip < 0)[0]):
        piece = piece[piece >= 0]
        for i in range(len(piece) - 2):
            a, b, c = piece[i], piece[i + 1], piece[i + 2]
            if a != b and b != c and a != c:
                triangles.append((a, b, c) if i % 2 == 0 else (b, a, c))
    triangles = numpy.array(triangles, dtype=numpy.int64)
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(points.copy(), deep=True))
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtk(numpy.arange(0, 3 * len(triangles) + 1, 3), deep=True),
                  numpy_to_vtk(triangles.ravel(), deep=True))
    mesh = vtkPolyData()
    mesh.SetPoints(vtk_points)
    mesh.SetPolys(cells)
    return mesh


def make_mesh(level):
    """Writes the subdivided mesh and a labels file; returns (mesh path, labels path, V, F)."""
    path = os.path.join(work, "igea_l%d.vtp" % level)
    labels = os.path.join(work, "igea_l%d_labels.txt" % level)
    subdivide = vtkLinearSubdivisionFilter()
    subdivide.SetInputData(read_igea())
    subdivide.SetNumberOfSubdivisions(level)
    subdivide.Update()
    mesh = subdivide.GetOutput()
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToNone()
    if not writer.Write():
        raise SystemExit("could not write " + path)
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(numpy.float64)
    triangles = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    centroids = points[triangles].mean(axis=1)
    low, high = points.min(axis=0), points.max(axis=0)
    radius = 0.04 * numpy.linalg.norm(high - low)

    # Two patches a fixed fraction of the box apart, so they keep their place at every level.
    def patch(fraction):
        target = low + fraction * (high - low)
        seed = centroids[numpy.argmin(numpy.linalg.norm(centroids - target, axis=1))]
        return numpy.nonzero(numpy.linalg.norm(centroids - seed, axis=1) < radius)[0]

    with open(labels, "w") as out:
        out.write("similar: " + " ".join(map(str, patch(numpy.array([0.5, 0.5, 1.0])))) + "\n")
        out.write("dissimilar: " + " ".join(map(str, patch(numpy.array([0.5, 0.5, 0.0])))) + "\n")
    return path, labels, mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()


def run(command):
    """Runs one step; returns (seconds, peak resident bytes, exit code). GNU time measures the
    peak: a child forked from this Python process would count the interpreter's pages too."""
    measure = os.path.join(work, "time.txt")
    process = subprocess.run(["/usr/bin/time", "-f", "%e %M", "-o", measure] + command,
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    with open(measure) as source:
        seconds, kilobytes = source.read().split()[-2:]
    if process.returncode != 0:
        error = process.stderr.decode(errors="replace").strip().splitlines()
        print("  %s: exit %d: %s" % (command[1], process.returncode, error[-1] if error else ""),
              flush=True)
    return float(seconds), int(kilobytes) * 1024, process.returncode


print("| mesh | vertices | faces | step | time | peak memory | bytes per vertex |")
print("|---|---:|---:|---|---:|---:|---:|")
for level in args.levels:
    mesh, labels, vertices, faces = make_mesh(level)
    out = lambda name: os.path.join(work, "igea_l%d_%s.vtp" % (level, name))  # noqa: E731
    commands = {
        "info": [args.selfsim, "info", mesh],
        "sdf": [args.selfsim, "sdf", mesh, "-o", out("sdf"), "-q"],
        "ssds": [args.selfsim, "ssds", mesh, "-o", out("ssds"), "-q"],
        "hks": [args.selfsim, "hks", mesh, "--eigenpairs", "100", "-o", out("hks"), "-q"],
        "similar": [args.selfsim, "similar", out("ssds"), "--labels", labels, "-o",
                    out("similar"), "-q"],
        "segment": [args.selfsim, "segment", out("ssds"), "--labels", labels, "-o",
                    out("segment"), "-q"],
    }
    for step in args.steps:
        seconds, peak, code = run(commands[step])
        shown = "%.1f s" % seconds if code == 0 else "failed (exit %d) after %.0f s" % (code,
                                                                                       seconds)
        print("| igea, 1-to-4 x%d | %d | %d | %s | %s | %.2f GiB | %.0f |" % (
            level, vertices, faces, step, shown, peak / 2**30, peak / vertices), flush=True)
