# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared by the examples: a renderer's scene written to a PNG, offscreen, on white."""
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkWindowToImageFilter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)


def write_png(renderer, png_file, size, view_axis=2, up_axis=1, zoom=1.0):
    """Renders renderer's actors looking along −view_axis (0, 1, 2: x, y, z) with up_axis up,
    the camera reset to fit them and zoomed, into a size × size PNG."""
    renderer.SetBackground(1.0, 1.0, 1.0)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(size, size)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(*[1.0 if d == view_axis else 0.0 for d in range(3)])
    camera.SetViewUp(*[1.0 if d == up_axis else 0.0 for d in range(3)])
    renderer.ResetCamera()
    camera.Zoom(zoom)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(png_file)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def write_panels(renderers, png_file, size, view_axis=2, up_axis=1, zoom=1.0, view_sign=1.0):
    """Renders the renderers side by side (each size × size) through one camera, set up as in
    write_png on the first renderer's actors (view_sign −1: from the other side), into one PNG."""
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(size * len(renderers), size)
    first = renderers[0]
    camera = first.GetActiveCamera()
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(*[view_sign if d == view_axis else 0.0 for d in range(3)])
    camera.SetViewUp(*[1.0 if d == up_axis else 0.0 for d in range(3)])
    first.ResetCamera()
    camera.Zoom(zoom)
    for i, renderer in enumerate(renderers):
        renderer.SetBackground(1.0, 1.0, 1.0)
        renderer.SetViewport(i / len(renderers), 0.0, (i + 1) / len(renderers), 1.0)
        renderer.SetActiveCamera(camera)
        window.AddRenderer(renderer)
    first.ResetCameraClippingRange()
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(png_file)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
