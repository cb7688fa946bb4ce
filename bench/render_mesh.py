#!/usr/bin/env python3
"""A picture of hexahedral meshes, exploded (each hexahedron shrunk about its
centre and moved away from the mesh's centre, so that inner cells show) and
coloured by its scaled Jacobian (VTK's vtkMeshQuality), the boundary as a
wireframe; one panel per mesh. Debian's python3-vtk9, rendered off screen
(under xvfb-run when there is no display: Debian's VTK renders through X).

    python3 bench/render_mesh.py MESH[:TITLE]... -o docs/img/untangled.png
"""
import argparse
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtk_quality  # noqa: E402  (re-executes under /usr/bin/python3 if needed)

if not os.environ.get("DISPLAY") and not os.environ.get("HEXCP_XVFB"):
    if not shutil.which("xvfb-run"):
        sys.exit("render_mesh.py: no display and no xvfb-run (Debian: apt-get install xvfb xauth)")
    os.environ["HEXCP_XVFB"] = "1"
    os.execvp("xvfb-run", ["xvfb-run", "-a", "-s", "-screen 0 1600x1200x24", sys.executable]
              + sys.argv)

from vtkmodules.vtkFiltersCore import vtkFeatureEdges  # noqa: E402
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, vtkUnstructuredGrid  # noqa: E402
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter  # noqa: E402
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGWriter  # noqa: E402
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkActor, vtkDataSetMapper, vtkPolyDataMapper,  # noqa: E402
                                         vtkRenderer, vtkRenderWindow, vtkTextActor,
                                         vtkWindowToImageFilter)
from vtkmodules.vtkCommonCore import vtkLookupTable  # noqa: E402
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401  (the render window's backend)


def lookup_table():
    lut = vtkLookupTable()
    lut.SetTableRange(0, 1)
    lut.SetHueRange(0.0, 0.33)  # red (0) to green (1)
    lut.Build()
    return lut


def exploded(grid, quality, shrink=0.85, spread=0.6):
    """Each cell shrunk about its centre and moved away from the mesh's
    centre, so that inner cells show; the cells keep their quality."""
    cells = []
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        cells.append([grid.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())])
    centre = [sum(p[d] for cell in cells for p in cell) / sum(len(c) for c in cells)
              for d in range(3)]
    pts = vtkPoints()
    out = vtkUnstructuredGrid()
    for cell in cells:
        mid = [sum(p[d] for p in cell) / len(cell) for d in range(3)]
        first = pts.GetNumberOfPoints()
        for p in cell:
            pts.InsertNextPoint(*[mid[d] + shrink * (p[d] - mid[d]) + spread * (mid[d] - centre[d])
                                  for d in range(3)])
        out.InsertNextCell(VTK_HEXAHEDRON, len(cell), range(first, first + len(cell)))
    out.SetPoints(pts)
    out.GetCellData().AddArray(quality)
    return out


def panel(path, title, lut, viewport):
    quality = vtkMeshQuality()
    quality.SetInputData(vtk_quality.grid_of(path))
    quality.SetHexQualityMeasureToScaledJacobian()
    quality.Update()
    parts = exploded(quality.GetOutput(), quality.GetOutput().GetCellData().GetArray("Quality"))
    cells = vtkDataSetMapper()
    cells.SetInputData(parts)
    cells.SetScalarModeToUseCellFieldData()
    cells.SelectColorArray("Quality")
    cells.SetLookupTable(lut)
    cells.SetScalarRange(0, 1)
    hexes = vtkActor()
    hexes.SetMapper(cells)
    # The outline: the edges of the mesh's boundary faces.
    surface = vtkGeometryFilter()
    surface.SetInputData(vtk_quality.grid_of(path))
    edges = vtkFeatureEdges()
    edges.SetInputConnection(surface.GetOutputPort())
    edges.BoundaryEdgesOff()
    edges.FeatureEdgesOn()
    edges.SetFeatureAngle(1)
    edges.ManifoldEdgesOff()
    edges.NonManifoldEdgesOff()
    outline_mapper = vtkPolyDataMapper()
    outline_mapper.SetInputConnection(edges.GetOutputPort())
    outline_mapper.ScalarVisibilityOff()
    outline = vtkActor()
    outline.SetMapper(outline_mapper)
    outline.GetProperty().SetColor(0.2, 0.2, 0.2)
    ren = vtkRenderer()
    ren.SetViewport(*viewport)
    ren.SetBackground(1, 1, 1)
    ren.AddActor(hexes)
    ren.AddActor(outline)
    text = vtkTextActor()
    text.SetInput(title)
    text.GetTextProperty().SetColor(0, 0, 0)
    text.GetTextProperty().SetFontSize(18)
    text.SetPosition(10, 10)
    ren.AddActor2D(text)
    cam = ren.GetActiveCamera()
    cam.Azimuth(35)
    cam.Elevation(25)
    ren.ResetCamera()
    cam.Zoom(1.1)
    return ren


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("meshes", nargs="+", help="MESH or MESH:TITLE")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--size", type=int, default=420, help="pixels per panel")
    args = ap.parse_args()
    n = len(args.meshes)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(args.size * n, args.size + 60)
    lut = lookup_table()
    for i, spec in enumerate(args.meshes):
        path, _, title = spec.partition(":")
        window.AddRenderer(panel(path, title or os.path.basename(path), lut,
                                 (i / n, 60 / (args.size + 60), (i + 1) / n, 1)))
    bar_ren = vtkRenderer()
    bar_ren.SetViewport(0, 0, 1, 60 / (args.size + 60))
    bar_ren.SetBackground(1, 1, 1)
    bar = vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetOrientationToHorizontal()
    bar.SetTitle("scaled Jacobian (VTK)")
    bar.GetTitleTextProperty().SetColor(0, 0, 0)
    bar.GetLabelTextProperty().SetColor(0, 0, 0)
    bar.SetNumberOfLabels(5)
    bar.SetPosition(0.25, 0.05)
    bar.SetWidth(0.5)
    bar.SetHeight(0.9)
    bar_ren.AddActor2D(bar)
    window.AddRenderer(bar_ren)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print("wrote", args.output)


if __name__ == "__main__":
    main()
