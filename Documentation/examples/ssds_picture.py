#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Compute the Smoothed Shape Diameter Signature of a mesh and render one scale to a PNG.

Usage (Debian's python3-vtk9; rendering needs a display, e.g. under xvfb-run):
    PYTHONPATH=build/release/lib/python3/dist-packages \\
    xvfb-run -a /usr/bin/python3 Documentation/examples/ssds_picture.py MESH OUT.png \\
        [--vtp OUT.vtp] [--scale FRACTION] [--scales N] [--rays N]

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


def render(polydata, component, png_file, size=(800, 800)):
    """Renders SSDS column `component` of polydata to png_file, offscreen."""
    array = polydata.GetPointData().GetArray("SSDS")
    polydata.GetPointData().SetActiveScalars("SSDS")
    normals = vtkPolyDataNormals()
    normals.SetInputData(polydata)
    normals.SplittingOff()
    lut = vtkLookupTable()
    lut.SetHueRange(0.667, 0.0)  # blue (thin) to red (thick)
    lut.Build()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(normals.GetOutputPort())
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("SSDS")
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
    args = parser.parse_args(argv)
    polydata, _ = compute_ssds(args.mesh, args.scales, args.rays)
    count = polydata.GetPointData().GetArray("SSDS").GetNumberOfComponents()
    component = min(count - 1, max(0, int(round(args.scale * (count - 1)))))
    t = polydata.GetFieldData().GetArray("SSDSScales").GetValue(component)
    if args.vtp:
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(args.vtp)
        writer.SetInputData(polydata)
        writer.Write()
    render(polydata, component, args.png)
    print("SSDS column %d of %d (t = %.6g) rendered to %s" % (component, count, t, args.png))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
