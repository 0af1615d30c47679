# SPDX-License-Identifier: GPL-3.0-or-later
"""Paint similar/dissimilar faces and draw a curve on a mesh; the similarity map recolours
after every stroke (Documentation/Algorithms.md §5.1 scenario A, §5, §7).

    python3 widgets_demo.py Data/human_man.obj

Keys: left drag paints similar, Shift + left (or right) dissimilar, Control + left erases,
`u` undoes a stroke; `m` switches between the brush and the curve widget (free-hand drag, `c`
closes the curve, BackSpace removes a point); `p` asks for 4 placements of the drawn curve.
With --play EVENTS a recorded interaction (vtkInteractorEventRecorder, StreamVersion 1.1) is
replayed instead, and --screenshot writes the window to a PNG (for headless runs under
xvfb-run).
"""
import argparse
import sys
import time

import selfsim
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkTubeFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkInteractorEventRecorder, vtkPolyDataMapper,
                                         vtkRenderer, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkWindowToImageFilter)
import vtkmodules.vtkInteractionStyle  # noqa: F401  (the default interactor style)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)


class Demo:
    def __init__(self, mesh_file, size=(800, 800)):
        reader = selfsim.vtkMeshReader()
        reader.SetFileName(mesh_file)
        ssds = selfsim.vtkSmoothShapeDiameterSignature()
        ssds.SetInputConnection(reader.GetOutputPort())
        ssds.Update()
        # The brush writes the Label array of this data object; the map reads it.
        self.mesh = vtkPolyData()
        self.mesh.ShallowCopy(ssds.GetOutput())
        self.map = selfsim.vtkSimilarityMap()
        self.map.SetInputData(self.mesh)
        self.map.SetSignatureArrayName("SSDS")

        self.lut = vtkLookupTable()
        self.lut.SetNumberOfTableValues(2)
        self.lut.SetTableValue(0, 0.80, 0.80, 0.80)
        self.lut.SetTableValue(1, 0.25, 0.55, 0.90)
        self.lut.SetTableRange(0, 1)
        self.mapper = vtkPolyDataMapper()
        self.mapper.SetInputData(self.mesh)
        self.mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(self.mapper)
        self.renderer = vtkRenderer()
        self.renderer.AddActor(actor)
        self.renderer.SetBackground(1.0, 1.0, 1.0)
        self.window = vtkRenderWindow()
        self.window.AddRenderer(self.renderer)
        self.window.SetSize(*size)
        self.window.SetMultiSamples(0)
        self.interactor = vtkRenderWindowInteractor()
        self.interactor.SetRenderWindow(self.window)
        self.renderer.ResetCamera()

        self.brush = selfsim.vtkLabelBrushWidget()
        self.brush.SetInteractor(self.interactor)
        self.brush.CreateDefaultRepresentation()
        self.brush.GetLabelBrushRepresentation().SetMesh(self.mesh)
        self.brush.AddObserver("EndInteractionEvent", self.recolour)
        self.curve = selfsim.vtkSurfaceCurveWidget()
        self.curve.SetInteractor(self.interactor)
        self.curve.CreateDefaultRepresentation()
        self.curve.GetSurfaceCurveRepresentation().SetMesh(self.mesh)
        self.suggestions = vtkActor()
        self.suggestions.GetProperty().SetColor(0.1, 0.3, 0.85)
        self.renderer.AddActor(self.suggestions)
        self.interactor.AddObserver("KeyPressEvent", self.key)
        self.interactor.Initialize()
        self.brush.On()

    def recolour(self, *_):
        """Reruns the cheap similarity step on the new labels and colours the mesh by it."""
        labels = self.mesh.GetCellData().GetArray("Label")
        if labels is None or labels.GetRange()[1] < 1:
            self.mapper.SetInputData(self.mesh)
            self.mapper.ScalarVisibilityOff()
            return
        start = time.perf_counter()
        self.map.Update()
        elapsed = 1e3 * (time.perf_counter() - start)
        out = self.map.GetOutput()
        similar = out.GetPointData().GetArray("Similar")
        count = sum(similar.GetValue(i) for i in range(similar.GetNumberOfTuples()))
        print("similar vertices: %d of %d (map update %.1f ms)"
              % (count, similar.GetNumberOfTuples(), elapsed))
        self.mapper.SetInputData(out)
        self.mapper.SetScalarModeToUsePointFieldData()
        self.mapper.SetColorModeToMapScalars()
        self.mapper.SelectColorArray("Similar")
        self.mapper.SetLookupTable(self.lut)
        self.mapper.SetScalarRange(0, 1)
        self.mapper.ScalarVisibilityOn()
        self.window.Render()

    def key(self, *_):
        symbol = self.interactor.GetKeySym()
        if symbol == "m":
            brush = self.brush.GetEnabled()
            self.brush.SetEnabled(not brush)
            self.curve.SetEnabled(brush)
        elif symbol == "p":
            self.propagate()

    def propagate(self):
        curve = vtkPolyData()
        self.curve.GetSurfaceCurveRepresentation().GetCurve(curve)
        if curve.GetNumberOfPoints() < 2:
            print("draw a curve first (m switches to the curve widget)")
            return
        propagation = selfsim.vtkCurvePropagation()
        propagation.SetInputData(self.mesh)
        propagation.SetCurveData(curve)
        propagation.SetNumberOfSuggestions(4)
        propagation.Update()
        tubes = vtkTubeFilter()
        tubes.SetInputConnection(propagation.GetOutputPort())
        tubes.SetRadius(0.003 * self.mesh.GetLength())
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(tubes.GetOutputPort())
        mapper.ScalarVisibilityOff()
        self.suggestions.SetMapper(mapper)
        print("suggestions: %d" % propagation.GetOutput().GetNumberOfLines())
        self.window.Render()

    def play(self, events_file):
        recorder = vtkInteractorEventRecorder()
        recorder.SetInteractor(self.interactor)
        recorder.SetFileName(events_file)
        recorder.Play()
        recorder.Off()

    def screenshot(self, png_file):
        self.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.Update()
        writer = vtkPNGWriter()
        writer.SetFileName(png_file)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mesh")
    parser.add_argument("--play", help="replay a recorded event stream, then exit")
    parser.add_argument("--screenshot", help="write the window to this PNG at the end")
    parser.add_argument("--size", type=int, default=800)
    args = parser.parse_args(argv)
    demo = Demo(args.mesh, (args.size, args.size))
    if args.play:
        demo.window.Render()
        demo.play(args.play)
    else:
        demo.window.Render()
        demo.interactor.Start()
    if args.screenshot:
        demo.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
