"""Opens fdem's VTU/PVTU/PVD output with VTK's own readers (used by the test
vtk_output): the last crack VTU of cracks.pvd must have the expected number
of line cells and the crack arrays; the last solution PVTU of solution.pvd
must have cells and the fragment field with the expected number of
fragments (deal.II writes cell fields as point data of the patches, constant
over each cell). Prints one verdict line per check.

usage: check_vtk_output.py DIRECTORY N_CRACKS N_FRAGMENTS
"""
import os
import sys
import xml.etree.ElementTree as ET

import vtk


def last_file(pvd):
    datasets = ET.parse(pvd).getroot().iter("DataSet")
    return os.path.join(os.path.dirname(pvd), list(datasets)[-1].get("file"))


def main():
    directory, n_cracks, n_fragments = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    cracks = vtk.vtkXMLUnstructuredGridReader()
    cracks.SetFileName(last_file(os.path.join(directory, "cracks.pvd")))
    cracks.Update()
    grid = cracks.GetOutput()
    print("cracks: VTK reads %d line cells, expected %d: %s" % (
        grid.GetNumberOfCells(), n_cracks,
        "ok" if grid.GetNumberOfCells() == n_cracks else "FAILED"))
    lines = all(grid.GetCellType(i) == vtk.VTK_LINE
                for i in range(grid.GetNumberOfCells()))
    print("cracks: all cells are lines: %s" % ("ok" if lines else "FAILED"))
    for name in ("mode", "mode_I_fraction", "time_of_breaking", "energy",
                 "length"):
        a = grid.GetCellData().GetArray(name)
        ok = a is not None and a.GetNumberOfTuples() == n_cracks
        print("cracks: cell array %s: %s" % (name, "ok" if ok else "FAILED"))

    solution = vtk.vtkXMLPUnstructuredGridReader()
    solution.SetFileName(last_file(os.path.join(directory, "solution.pvd")))
    solution.Update()
    grid = solution.GetOutput()
    print("solution: has cells: %s" % (
        "ok" if grid.GetNumberOfCells() > 0 else "FAILED"))
    f = grid.GetPointData().GetArray("fragment")
    ok = f is not None and int(round(f.GetRange()[1])) + 1 == n_fragments
    print("solution: fragment field with %d fragments: %s" % (
        n_fragments, "ok" if ok else "FAILED"))


main()
