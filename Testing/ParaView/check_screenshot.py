# SPDX-License-Identifier: BSD-3-Clause
"""check_screenshot.py REPORT PNG: the GUI run went through and the picture shows
the shape (grey) with its centerline (red), not a blank view."""
import sys

from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGReader

report, png = sys.argv[1:3]
text = open(report).read()
print(text)
assert "done" in text, "the GUI script failed"
assert "reader OFFReader" in text, "File > Open did not use the plugin's OFF reader"
reader = vtkPNGReader()
reader.SetFileName(png)
reader.Update()
pixels = numpy_support.vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3].astype(
    int
)
dims = reader.GetOutput().GetDimensions()
assert dims[0] == 900 and dims[1] == 700, dims
background = (pixels.min(axis=1) > 245).mean()
coloured = ((pixels[:, 0] > 120) & (pixels[:, 0] - pixels[:, 1] > 60)).mean()
grey = ((pixels.max(axis=1) - pixels.min(axis=1) < 25) & (pixels.max(axis=1) < 235)).mean()
print("background %.2f, coloured %.4f, grey %.3f" % (background, coloured, grey))
assert 0.2 < background < 0.98, "the view is blank or full"
assert coloured > 0.002, "no red centerline in the picture"
assert grey > 0.02, "no surface in the picture"
