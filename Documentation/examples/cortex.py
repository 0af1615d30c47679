#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Cortical surfaces (Documentation/Workflows.md): fsaverage5 from GIfTI with its sulcal depth
and curvature, HKS and SSDS on the cortex, similarity maps from one labeled gyral crown and from
one sulcal fundus, and the left hemisphere against the right.

- The left and right pial surfaces, the left sulc and curv are read from nilearn's fsaverage5
  (GIfTI, gzip-wrapped) with vtkGIfTIReader and vtkGIfTIDataReader.
- One gyral crown is labeled similar: a stroke of 40 vertices along the crown (breadth first
  through vertices of sulc < -0.5; FreeSurfer's sulc is negative on gyri, positive in sulci)
  from a typical crown vertex (sulc and curv nearest the crowns' medians), and one fundus
  dissimilar (the same through sulc > 0.5); then the roles are swapped.
- The maps are computed on a multi-scale mean curvature (VTK's mean curvature smoothed at 40
  scales by SSDS's smoothing: vtkSmoothShapeDiameterSignature with ShapeDiameterArrayName), and
  for comparison on SSDS and HKS. Printed per map: the similar vertices, in how many connected
  groups (the other crowns or fundi lighting up), the share on the intended side (sulc < 0 for
  the crown's map, > 0 for the fundus'), the share of crown (fundus) vertices reached.
- The right hemisphere: fsaverage's hemispheres share their face list, but vertex i of the left
  is not vertex i of the right (the median distance from a left vertex to its index-mate's
  mirror image is 41 mm), so the labels go across by mirror image (x -> -x) and nearest vertex,
  the map is computed there, and the two maps are compared through the mirror (Dice).

Exits 3 when a map of the multi-scale mean curvature has a precision below 0.85 or lights up
fewer than 5 groups. Writes OUT_PREFIX_sulc_similarity.png: sulcal depth, the crown's map and
the fundus' map side by side (lateral view of the left hemisphere).

Usage: PYTHONPATH=build/release/lib/python3/dist-packages \\
       xvfb-run -a /usr/bin/python3 Documentation/examples/cortex.py OUT_PREFIX \\
       [--signature mean-curvature|ssds|hks|curv] [--scales N] [--surface pial|white] [--no-compare]
"""
import argparse
import collections
import os
import sys

import numpy as np
import selfsim
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersGeneral import vtkCurvatures
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow

import picture  # Documentation/examples/picture.py: the examples' shared drawing

HERE = os.path.dirname(os.path.abspath(__file__))
TITLES = {"mean-curvature": "multi-scale mean curvature", "ssds": "SSDS", "hks": "HKS",
          "curv": "multi-scale curv"}
FSAVERAGE = os.path.join(HERE, "..", "..", "..", "shared", "data", "nilearn-fsaverage5")


def read_hemisphere(side, surface_name):
    surface = selfsim.vtkGIfTIReader()
    surface.SetFileName(os.path.join(FSAVERAGE, "%s_%s.gii.gz" % (surface_name, side)))
    surface.Update()
    if side != "left":
        return surface.GetOutput()
    sulc = selfsim.vtkGIfTIDataReader()
    sulc.SetInputConnection(surface.GetOutputPort())
    sulc.SetFileName(os.path.join(FSAVERAGE, "sulc_left.gii.gz"))
    curv = selfsim.vtkGIfTIDataReader()
    curv.SetInputConnection(sulc.GetOutputPort())
    curv.SetFileName(os.path.join(FSAVERAGE, "curv_left.gii.gz"))
    curv.Update()
    return curv.GetOutput()


def signature(mesh, kind, scales):
    if kind in ("ssds", "curv", "mean-curvature"):
        filter_ = selfsim.vtkSmoothShapeDiameterSignature()
        if kind == "curv":
            # SSDS's multi-scale smoothing applied to FreeSurfer's curvature instead of the
            # shape diameter (the output keeps the name SSDS).
            filter_.SetShapeDiameterArrayName("Curv")
        elif kind == "mean-curvature":
            # The same smoothing of the mean curvature VTK computes (both hemispheres have it).
            curvatures = vtkCurvatures()
            curvatures.SetCurvatureTypeToMean()
            curvatures.SetInputData(mesh)
            curvatures.Update()
            mesh = curvatures.GetOutput()
            filter_.SetShapeDiameterArrayName("Mean_Curvature")
    else:
        filter_ = selfsim.vtkHeatKernelSignature()
    filter_.SetNumberOfScales(scales)
    filter_.SetInputData(mesh)
    filter_.Update()
    result = vtkPolyData()
    result.ShallowCopy(filter_.GetOutput())
    return result


def neighbours(faces, n):
    adjacent = [set() for _ in range(n)]
    for a, b, c in faces:
        adjacent[a].update((b, c))
        adjacent[b].update((a, c))
        adjacent[c].update((a, b))
    return adjacent


def patch(adjacent, seed, size, allowed):
    """The size vertices nearest to seed along edges through allowed vertices (breadth first):
    a stroke along the crown (or the fundus), not across its banks."""
    seen, queue = {seed}, collections.deque([seed])
    order = []
    while queue and len(order) < size:
        v = queue.popleft()
        order.append(v)
        for w in sorted(adjacent[v]):
            if w not in seen and allowed[w]:
                seen.add(w)
                queue.append(w)
    return set(order)


def typical(sulc, region, curv):
    """A typical vertex of a region (not its extreme: a user labels an ordinary crown): the one
    whose sulc and curv are nearest the region's medians."""
    ids = np.nonzero(region)[0]
    distance = np.abs(sulc[ids] - np.median(sulc[ids])) / np.std(sulc[ids]) + \
        np.abs(curv[ids] - np.median(curv[ids])) / np.std(curv[ids])
    return int(ids[np.argmin(distance)])


def labels_for(faces, similar, dissimilar):
    label = np.zeros(len(faces), dtype=np.uint8)
    label[[all(v in similar for v in f) for f in faces]] = 1
    label[[all(v in dissimilar for v in f) for f in faces]] = 2
    array = numpy_to_vtk(label, deep=True)
    array.SetName("Label")
    return array


def similarity(mesh, kind, label):
    labeled = vtkPolyData()
    labeled.ShallowCopy(mesh)
    labeled.GetCellData().AddArray(label)
    map_ = selfsim.vtkSimilarityMap()
    map_.SetInputData(labeled)
    map_.SetSignatureArrayName("HKS" if kind == "hks" else "SSDS")
    map_.Update()
    if map_.GetErrorCode() != 0:
        raise SystemExit("the similarity map failed")
    return vtk_to_numpy(map_.GetOutput().GetPointData().GetArray("Similar")).astype(bool)


def components(adjacent, marked):
    """The connected groups of marked vertices (the crowns a map lights up)."""
    left, count = set(np.nonzero(marked)[0]), 0
    while left:
        count += 1
        stack = [left.pop()]
        while stack:
            for w in adjacent[stack.pop()]:
                if w in left:
                    left.remove(w)
                    stack.append(w)
    return count


def render(mesh, panels, png):
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(1500, 560)
    normals = vtkPolyDataNormals()
    normals.SetInputData(mesh)
    normals.SplittingOff()
    normals.Update()
    for index, (title, values, lut_range, colours) in enumerate(panels):
        surface = vtkPolyData()
        surface.ShallowCopy(normals.GetOutput())
        array = numpy_to_vtk(values.astype(np.float64), deep=True)
        array.SetName("Shown")
        surface.GetPointData().SetScalars(array)
        lut = vtkLookupTable()
        if colours is None:  # a grey ramp: gyri light, sulci dark, as neuroimaging tools show
            lut.SetNumberOfTableValues(256)
            lut.SetHueRange(0, 0)
            lut.SetSaturationRange(0, 0)
            lut.SetValueRange(0.92, 0.3)
            lut.SetAlphaRange(1, 1)
        else:
            lut.SetNumberOfTableValues(len(colours))
            for i, colour in enumerate(colours):
                lut.SetTableValue(i, *colour, 1.0)
        lut.SetRange(*lut_range)
        if colours is None:
            lut.ForceBuild()
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(surface)
        mapper.SetLookupTable(lut)
        mapper.SetScalarRange(*lut_range)
        mapper.SetScalarModeToUsePointData()
        actor = vtkActor()
        actor.SetMapper(mapper)
        renderer = vtkRenderer()
        renderer.SetViewport(index / len(panels), 0, (index + 1) / len(panels), 1)
        renderer.SetBackground(1, 1, 1)
        renderer.AddActor(actor)
        camera = renderer.GetActiveCamera()
        camera.SetFocalPoint(0, 0, 0)
        camera.SetPosition(-1, 0, 0)  # the left hemisphere's lateral side
        camera.SetViewUp(0, 0, 1)
        renderer.ResetCamera()
        camera.Zoom(1.45)
        renderer.AddActor2D(picture.title_actor(title, 20))
        window.AddRenderer(renderer)
    picture.write_window(window, png)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("prefix")
    parser.add_argument("--signature", choices=("mean-curvature", "ssds", "hks", "curv"),
                        default="mean-curvature")
    parser.add_argument("--scales", type=int, default=40)
    parser.add_argument("--surface", choices=("pial", "white"), default="pial")
    parser.add_argument("--no-compare", dest="compare", action="store_false",
                        help="skip the SSDS and HKS maps computed for comparison")
    args = parser.parse_args(argv)
    if not os.path.exists(os.path.join(FSAVERAGE, "pial_left.gii.gz")):
        print("skipped: fsaverage5 is not in ../shared/data")
        return 0
    left = read_hemisphere("left", args.surface)
    right = read_hemisphere("right", args.surface)
    faces = vtk_to_numpy(left.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    right_faces = vtk_to_numpy(right.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    n = left.GetNumberOfPoints()
    sulc = vtk_to_numpy(left.GetPointData().GetArray("Sulc"))
    curv = vtk_to_numpy(left.GetPointData().GetArray("Curv"))
    print("fsaverage5 left " + args.surface + ": %d vertices, %d faces; sulc in [%.2f, %.2f], curv in [%.2f, %.2f]"
          % (n, len(faces), sulc.min(), sulc.max(), curv.min(), curv.max()))
    print("left and right share the face list: %s" % bool(np.array_equal(faces, right_faces)))
    points = vtk_to_numpy(left.GetPoints().GetData()).astype(np.float64)
    right_points = vtk_to_numpy(right.GetPoints().GetData()).astype(np.float64)
    mirrored = right_points * np.array([-1.0, 1.0, 1.0])
    print("median distance of a left vertex to its index-mate's mirror image: %.1f mm"
          % np.median(np.linalg.norm(points - mirrored, axis=1)))

    adjacent = neighbours(faces, n)
    gyral, crowns = sulc < 0.0, sulc < -0.5
    sulcal, fundi = sulc > 0.0, sulc > 0.5
    crown = patch(adjacent, typical(sulc, crowns, curv), 40, crowns)
    fundus = patch(adjacent, typical(sulc, fundi, curv), 40, fundi)
    failed = False
    kinds = [args.signature] + ([k for k in ("ssds", "hks") if k != args.signature]
                                if args.compare else [])
    for kind in kinds:
        left_signature = signature(left, kind, args.scales)
        maps = {}
        for name, similar_part, other in (("gyral crown", crown, fundus),
                                          ("sulcal fundus", fundus, crown)):
            maps[name] = similarity(left_signature, kind, labels_for(faces, similar_part, other))
        for name, right_side, reach in (("gyral crown", gyral, crowns),
                                        ("sulcal fundus", sulcal, fundi)):
            similar = maps[name]
            precision = float(right_side[similar].mean()) if similar.any() else 0.0
            groups = components(adjacent, similar)
            print("%s (%s): %d of %d vertices similar in %d groups; precision %.3f, reaches %.3f "
                  "of the %s vertices; mean sulc %.3f (others %.3f)"
                  % (name, TITLES[kind], similar.sum(), n, groups, precision,
                     float(similar[reach].mean()),
                     "crown" if name.startswith("gyral") else "fundus",
                     float(sulc[similar].mean()), float(sulc[~similar].mean())))
            # The checks, on the signature the pictures show: each map stays on its side, in
            # many places (the other crowns and fundi light up, not one patch).
            if kind == args.signature:
                failed = failed or precision < 0.85 or groups < 5
        if kind == args.signature:
            from_crown, from_fundus = maps["gyral crown"], maps["sulcal fundus"]
        if kind == "curv":
            print("right hemisphere: the shared data has no curv for it")
            continue
        # The right hemisphere: the crown label goes across by mirror image and nearest vertex.
        def nearest(vertices):
            return {int(np.argmin(np.linalg.norm(mirrored - points[v], axis=1)))
                    for v in vertices}
        right_signature = signature(right, kind, args.scales)
        right_similar = similarity(right_signature, kind,
                                   labels_for(right_faces, nearest(crown), nearest(fundus)))
        mate = np.array([int(np.argmin(np.linalg.norm(mirrored - p, axis=1))) for p in points])
        across = right_similar[mate]
        crown_map = maps["gyral crown"]
        dice = 2.0 * np.sum(across & crown_map) / max(1, across.sum() + crown_map.sum())
        print("right hemisphere (%s), crown label mirrored: %d of %d vertices similar; Dice with "
              "the left map through the mirror %.3f" % (TITLES[kind], right_similar.sum(), n, dice))

    png = args.prefix + "_sulc_similarity.png"
    render(left, [("Sulcal depth (sulc)", sulc, (-1.2, 1.2), None),
                  ("Similar to one gyral crown", from_crown.astype(float),
                   (0, 1), [(0.82, 0.82, 0.82), (0.95, 0.45, 0.1)]),
                  ("Similar to one sulcal fundus", from_fundus.astype(float),
                   (0, 1), [(0.82, 0.82, 0.82), (0.2, 0.45, 0.9)])], png)
    print("wrote " + png)
    return 3 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
