#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""VMTK's measures of a centerline (the peer of bench/realdata/geometry.py).

    vmtk-env/bin/python bench/realdata/vmtk_geometry.py CENTERLINE.vtp SURFACE OUTPUT.vtp

Runs vmtkcenterlinegeometry, vmtkcenterlineattributes and vmtkcenterlinesections
(default parameters) under VMTK's own Python (3.12, `pip install vmtk`: see
../shared/TOOLCHAIN.md, "Peers") and writes the centerline with all their arrays;
prints the seconds the sections took.
"""
import sys
import time

from vmtk import vmtkscripts


def main():
    reader = vmtkscripts.vmtkSurfaceReader()
    reader.InputFileName = sys.argv[1]
    reader.Execute()
    surface = vmtkscripts.vmtkSurfaceReader()
    surface.InputFileName = sys.argv[2]
    surface.Execute()
    geometry = vmtkscripts.vmtkCenterlineGeometry()
    geometry.Centerlines = reader.Surface
    geometry.Execute()
    attributes = vmtkscripts.vmtkCenterlineAttributes()
    attributes.Centerlines = geometry.Centerlines
    attributes.Execute()
    start = time.perf_counter()
    sections = vmtkscripts.vmtkCenterlineSections()
    sections.Surface = surface.Surface
    sections.Centerlines = attributes.Centerlines
    sections.Execute()
    seconds = time.perf_counter() - start
    writer = vmtkscripts.vmtkSurfaceWriter()
    writer.Surface = sections.Centerlines
    writer.OutputFileName = sys.argv[3]
    writer.Execute()
    print("%.3f" % seconds)


if __name__ == "__main__":
    main()
