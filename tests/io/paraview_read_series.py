"""Run by pvpython (see check_paraview.py): opens an XDMF file with ParaView's Xdmf3 reader and
prints, as JSON, what ParaView sees: the time steps and, per step, points, cells (also after
ExtractSurface, which the default representations use) and the point arrays with their values."""
import json
import sys

from paraview import servermanager
from paraview.simple import ExtractSurface, Xdmf3ReaderS
from vtkmodules.util.numpy_support import vtk_to_numpy


def main():
    reader = Xdmf3ReaderS(FileName=[sys.argv[1]])
    surface = ExtractSurface(Input=reader)
    steps = []
    for time in reader.TimestepValues:
        reader.UpdatePipeline(time)
        surface.UpdatePipeline(time)
        grid = servermanager.Fetch(reader)
        point_data = grid.GetPointData()
        arrays = {}
        for k in range(point_data.GetNumberOfArrays()):
            array = point_data.GetArray(k)
            arrays[array.GetName()] = {"type": array.GetDataTypeAsString(),
                                       "components": array.GetNumberOfComponents(),
                                       "values": vtk_to_numpy(array).tolist()}
        arrays["position"] = {"type": grid.GetPoints().GetData().GetDataTypeAsString(), "components": 3,
                              "values": vtk_to_numpy(grid.GetPoints().GetData()).tolist()}
        steps.append({"time": time, "points": grid.GetNumberOfPoints(), "cells": grid.GetNumberOfCells(),
                      "surface_points": surface.GetDataInformation().GetNumberOfPoints(), "arrays": arrays})
    print("JSON:" + json.dumps({"times": list(reader.TimestepValues), "steps": steps}))


main()
