# SPDX-License-Identifier: BSD-3-Clause
"""Run inside the ParaView GUI (paraview --script): open the sample, extract its
centerline with the plugin, show it and save a screenshot. The GUI swallows
print(), so findings go to the file given by CENTERLINEVOTE_GUI_REPORT."""
import os
import traceback

report = open(os.environ["CENTERLINEVOTE_GUI_REPORT"], "w")
try:
    from paraview.simple import (
        ColorBy,
        GetActiveViewOrCreate,
        OpenDataFile,
        Render,
        ResetCamera,
        SaveScreenshot,
        Show,
        Tube,
        CenterlineExtraction,
    )

    sample = os.environ["CENTERLINEVOTE_SAMPLE"]
    reader = OpenDataFile(sample)
    report.write("reader %s\n" % reader.GetXMLName())
    extract = CenterlineExtraction(Input=reader, AccumulationDistance=8.0)
    tubes = Tube(Input=extract, Radius=0.6)
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [900, 700]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    surface = Show(reader, view)
    surface.Opacity = 0.3
    surface.DiffuseColor = [0.75, 0.78, 0.82]
    centerline = Show(tubes, view)
    ColorBy(centerline, None)
    centerline.DiffuseColor = [0.85, 0.1, 0.1]  # a colour the check can find
    view.CameraPosition = [12, -40, 60]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    ResetCamera(view)
    Render(view)
    SaveScreenshot(os.environ["CENTERLINEVOTE_GUI_SCREENSHOT"], view, ImageResolution=[900, 700])
    info = extract.GetDataInformation()
    report.write("points %d cells %d\n" % (info.GetNumberOfPoints(), info.GetNumberOfCells()))
    report.write("done\n")
except Exception:
    report.write("error\n" + traceback.format_exc())
report.close()
os._exit(0)
