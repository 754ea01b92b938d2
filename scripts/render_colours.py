#!/usr/bin/python3
"""Renders one PLY mesh with its vertex colours off-screen into a PNG, seen from -z (the PCL
sensor frame). Usage: xvfb-run -a /usr/bin/python3 scripts/render_colours.py out.png mesh.ply label
"""
import sys, vtk
out, path, label = sys.argv[1], sys.argv[2], sys.argv[3]
W, H = 900, 700
win = vtk.vtkRenderWindow(); win.SetOffScreenRendering(1); win.SetSize(W, H)
r = vtk.vtkPLYReader(); r.SetFileName(path); r.Update(); poly = r.GetOutput()
ren = vtk.vtkRenderer(); ren.SetBackground(1, 1, 1)
m = vtk.vtkPolyDataMapper(); m.SetInputData(poly); m.SetScalarModeToUsePointData(); m.SetColorModeToDirectScalars(); m.ScalarVisibilityOn()
a = vtk.vtkActor(); a.SetMapper(m); a.GetProperty().SetInterpolationToGouraud(); a.GetProperty().SetAmbient(0.6); a.GetProperty().SetDiffuse(0.4)
ren.AddActor(a)
t = vtk.vtkTextActor(); t.SetInput(label); t.GetTextProperty().SetColor(0, 0, 0); t.GetTextProperty().SetFontSize(18); t.SetPosition(8, 8)
ren.AddActor2D(t)
b = poly.GetBounds(); cx, cy, cz = [(b[2*i]+b[2*i+1])/2 for i in range(3)]
cam = ren.GetActiveCamera(); cam.SetFocalPoint(cx, cy, cz); cam.SetPosition(cx, cy, cz - 1.0); cam.SetViewUp(0, -1, 0)
ren.ResetCamera(); cam.Zoom(2.4)
win.AddRenderer(ren); win.Render()
w = vtk.vtkWindowToImageFilter(); w.SetInput(win); w.Update()
p = vtk.vtkPNGWriter(); p.SetFileName(out); p.SetInputConnection(w.GetOutputPort()); p.Write()
