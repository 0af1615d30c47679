#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Compute a multi-scale signature of a mesh (SSDS, HKS or WKS) and render one scale to a PNG.

Usage (Debian's python3-vtk9; rendering needs a display, e.g. under xvfb-run):
    PYTHONPATH=build/release/lib/python3/dist-packages \\
    xvfb-run -a /usr/bin/python3 Documentation/examples/ssds_picture.py MESH OUT.png \\
        [--signature ssds|hks|wks] [--vtp OUT.vtp] [--scale FRACTION] [--scales N] [--rays N]
        [--eigenpairs N]

--scale picks the column at that fraction of the scale list (default 0.5).
"""
import argparse
import sys

import selfsim
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)


def compute_ssds(mesh_file, scales=100, rays=64):
    """Reads a mesh and returns (vtkPolyData with SSDS, the filter)."""
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(mesh_file)
    ssds = selfsim.vtkSmoothShapeDiameterSignature()
    ssds.SetInputConnection(reader.GetOutputPort())
    ssds.SetNumberOfScales(scales)
    ssds.GetShapeDiameterFunction().SetNumberOfRays(rays)
    ssds.Update()
    if ssds.GetErrorCode() != 0:
        raise RuntimeError("SSDS failed on %s" % mesh_file)
    return ssds.GetOutput(), ssds


def compute_spectral(mesh_file, kind, scales=100, eigenpairs=200):
    """Reads a mesh and returns vtkPolyData with the HKS or WKS array."""
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(mesh_file)
    signature = selfsim.vtkHeatKernelSignature() if kind == "hks" else selfsim.vtkWaveKernelSignature()
    signature.SetInputConnection(reader.GetOutputPort())
    signature.SetNumberOfScales(scales)
    signature.GetEigenpairs().SetNumberOfEigenpairs(eigenpairs)
    signature.Update()
    if signature.GetErrorCode() != 0:
        raise RuntimeError("%s failed on %s" % (kind.upper(), mesh_file))
    return signature.GetOutput()


def render(polydata, component, png_file, size=(800, 800), name="SSDS"):
    """Renders column `component` of the multi-scale array `name` to png_file, offscreen."""
    array = polydata.GetPointData().GetArray(name)
    polydata.GetPointData().SetActiveScalars(name)
    normals = vtkPolyDataNormals()
    normals.SetInputData(polydata)
    normals.SplittingOff()
    lut = vtkLookupTable()
    lut.SetHueRange(0.667, 0.0)  # blue (thin) to red (thick)
    lut.Build()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(normals.GetOutputPort())
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray(name)
    mapper.SetArrayComponent(component)
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(array.GetRange(component))
    mapper.ScalarVisibilityOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(1.0, 1.0, 1.0)
    renderer.ResetCamera()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(*size)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(png_file)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    return grab.GetOutput()


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh")
    parser.add_argument("png")
    parser.add_argument("--vtp", help="also write the mesh with its SSDS array")
    parser.add_argument("--scale", type=float, default=0.5)
    parser.add_argument("--scales", type=int, default=100)
    parser.add_argument("--rays", type=int, default=64)
    parser.add_argument("--eigenpairs", type=int, default=200)
    parser.add_argument("--signature", choices=("ssds", "hks", "wks"), default="ssds")
    args = parser.parse_args(argv)
    name = args.signature.upper()
    if args.signature == "ssds":
        polydata, _ = compute_ssds(args.mesh, args.scales, args.rays)
    else:
        polydata = compute_spectral(args.mesh, args.signature, args.scales, args.eigenpairs)
    count = polydata.GetPointData().GetArray(name).GetNumberOfComponents()
    component = min(count - 1, max(0, int(round(args.scale * (count - 1)))))
    t = polydata.GetFieldData().GetArray(name + "Scales").GetValue(component)
    if args.vtp:
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(args.vtp)
        writer.SetInputData(polydata)
        writer.Write()
    render(polydata, component, args.png, name=name)
    print("%s column %d of %d (scale %.6g) rendered to %s" % (name, component, count, t, args.png))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
