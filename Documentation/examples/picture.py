# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared by the examples: a mesh's smooth-shaded mapper, tubes along lines, and renderers'
scenes written to a PNG, offscreen, on white."""
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals, vtkTubeFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)


def smooth_mapper(polydata, colour_array=None, direct=False):
    """A mapper of polydata with point normals (no splitting, so the surface shades smoothly),
    coloured by the point array colour_array when given (its values as colours when direct, else
    through the mapper's lookup table), else not coloured."""
    normals = vtkPolyDataNormals()
    normals.SetInputData(polydata)
    normals.SplittingOff()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(normals.GetOutputPort())
    if colour_array:
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray(colour_array)
        mapper.ScalarVisibilityOn()
        if direct:
            mapper.SetColorModeToDirectScalars()
    else:
        mapper.ScalarVisibilityOff()
    return mapper


def tube_actor(lines, radius, rgb):
    """An actor of tubes of the given radius along the lines of a polydata, in one colour."""
    tubes = vtkTubeFilter()
    tubes.SetInputData(lines)
    tubes.SetRadius(radius)
    tubes.SetNumberOfSides(8)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(tubes.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*rgb)
    return actor


def write_png(renderer, png_file, size, view_axis=2, up_axis=1, zoom=1.0):
    """Renders renderer's actors looking along −view_axis (0, 1, 2: x, y, z) with up_axis up,
    the camera reset to fit them and zoomed, into a size × size PNG."""
    write_panels([renderer], png_file, size, view_axis, up_axis, zoom)


def write_panels(renderers, png_file, size, view_axis=2, up_axis=1, zoom=1.0, view_sign=1.0):
    """Renders the renderers side by side (each size × size) through one camera, set up as in
    write_png on the first renderer's actors (view_sign −1: from the other side), into one PNG."""
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(size * len(renderers), size)
    for i, renderer in enumerate(renderers):
        renderer.SetBackground(1.0, 1.0, 1.0)
        renderer.SetViewport(i / len(renderers), 0.0, (i + 1) / len(renderers), 1.0)
        window.AddRenderer(renderer)
    first = renderers[0]
    camera = first.GetActiveCamera()
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(*[view_sign if d == view_axis else 0.0 for d in range(3)])
    camera.SetViewUp(*[1.0 if d == up_axis else 0.0 for d in range(3)])
    first.ResetCamera()
    camera.Zoom(zoom)
    for renderer in renderers[1:]:
        renderer.SetActiveCamera(camera)
    write_window(window, png_file)


def write_window(window, png_file):
    """Renders window and writes what it shows to a PNG."""
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(png_file)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def title_actor(text, font_size=18):
    """A black caption in the lower left corner of a renderer."""
    from vtkmodules.vtkRenderingCore import vtkTextActor
    import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)
    actor = vtkTextActor()
    actor.SetInput(text)
    actor.GetTextProperty().SetFontSize(font_size)
    actor.GetTextProperty().SetColor(0, 0, 0)
    actor.SetPosition(10, 10)
    return actor
