#!/usr/bin/python3
"""Reads an fdem PVD collection with VTK's own readers and prints, for the
last time, the number of cells, points and the field names: the check that
ParaView will open what fdem wrote."""
import sys
import xml.etree.ElementTree as ET
import os
import vtk

pvd = sys.argv[1]
root = ET.parse(pvd).getroot()
sets = root.find("Collection").findall("DataSet")
last = os.path.join(os.path.dirname(pvd), sets[-1].get("file"))
if last.endswith(".pvtu"):
    reader = vtk.vtkXMLPUnstructuredGridReader()
else:
    reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(last)
reader.Update()
grid = reader.GetOutput()
pd = grid.GetPointData()
names = sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()))
print("times", len(sets))
print("cells", grid.GetNumberOfCells())
print("points", grid.GetNumberOfPoints())
print("fields", " ".join(names))
