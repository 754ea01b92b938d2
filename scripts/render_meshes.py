#!/usr/bin/python3
"""Renders PLY meshes off-screen, one row each, from a scanner looking down -z and turned 70 degrees,
front faces tan and back faces red, into one PNG (VTK 9 from Debian: python3-vtk9; run under
xvfb-run from xvfb; scripts/setup.sh --bench installs both).

Usage: xvfb-run -a /usr/bin/python3 scripts/render_meshes.py out.png mesh1.ply label1 [mesh2.ply label2 ...]
"""
import sys
import vtk

if len(sys.argv) < 4 or len(sys.argv) % 2 != 0:
    sys.exit(__doc__)
out = sys.argv[1]
meshes = [(sys.argv[i], sys.argv[i + 1]) for i in range(2, len(sys.argv), 2)]
W, H = 640, 560
win = vtk.vtkRenderWindow(); win.SetOffScreenRendering(1)
win.SetSize(W*2, H*len(meshes))
views = [(0, 0), (70, 0)]  # azimuth, elevation from the scanner's +z view
def reader(p):
    r = vtk.vtkPLYReader(); r.SetFileName(p); r.Update(); return r.GetOutput()
bounds = reader(meshes[0][0]).GetBounds()
for row, (path, label) in enumerate(meshes):
    poly = reader(path)
    for col, (az, el) in enumerate(views):
        ren = vtk.vtkRenderer()
        ren.SetViewport(col/2, 1-(row+1)/len(meshes), (col+1)/2, 1-row/len(meshes))
        ren.SetBackground(1, 1, 1)
        m = vtk.vtkPolyDataMapper(); m.SetInputData(poly)
        a = vtk.vtkActor(); a.SetMapper(m)
        p = a.GetProperty(); p.SetColor(0.85, 0.75, 0.55); p.EdgeVisibilityOn(); p.SetEdgeColor(0.2, 0.2, 0.2)
        p.SetInterpolationToFlat(); p.SetLineWidth(0.6)
        a.GetProperty().BackfaceCullingOff()
        back = vtk.vtkProperty(); back.SetColor(0.8, 0.2, 0.2); a.SetBackfaceProperty(back)
        ren.AddActor(a)
        t = vtk.vtkTextActor(); t.SetInput(label + ("  (scanner view)" if col == 0 else "  (turned 70 deg)"))
        t.GetTextProperty().SetColor(0, 0, 0); t.GetTextProperty().SetFontSize(16); t.SetPosition(8, 8)
        ren.AddActor2D(t)
        cam = ren.GetActiveCamera()
        cx, cy, cz = [(bounds[2*i]+bounds[2*i+1])/2 for i in range(3)]
        cam.SetFocalPoint(cx, cy, cz); cam.SetPosition(cx, cy, cz + 1.0); cam.SetViewUp(0, 1, 0)
        cam.Azimuth(az); cam.Elevation(el)
        ren.ResetCamera(bounds); cam.Zoom(1.3)
        win.AddRenderer(ren)
win.Render()
w2i = vtk.vtkWindowToImageFilter(); w2i.SetInput(win); w2i.Update()
wr = vtk.vtkPNGWriter(); wr.SetFileName(out); wr.SetInputConnection(w2i.GetOutputPort()); wr.Write()
print("wrote", out)
