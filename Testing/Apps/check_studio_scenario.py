#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks the studio's scenario A output (selfsim-studio ... --save OUT.vtp on Data/creature.vtp):
the similar vertices must match the four fingers (Part 1-4) with IoU >= 0.8.

Usage: check_studio_scenario.py OUT.vtp
"""
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def main(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    similar = mesh.GetPointData().GetArray("Similar")
    part = mesh.GetPointData().GetArray("Part")
    if similar is None or part is None:
        print("%s has no Similar or Part array" % path)
        return 1
    both = either = 0
    for i in range(mesh.GetNumberOfPoints()):
        s = similar.GetValue(i) != 0
        f = 1 <= part.GetValue(i) <= 4
        both += s and f
        either += s or f
    iou = both / either if either else 0.0
    print("scenario A: IoU of the similar vertices with the fingers %.3f" % iou)
    return 0 if iou >= 0.8 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
