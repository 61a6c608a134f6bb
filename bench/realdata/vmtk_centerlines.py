#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""VMTK's seedless centerlines of a surface (the peer of bench/realdata/aorta.py).

    vmtk-env/bin/python bench/realdata/vmtk_centerlines.py SURFACE OUTPUT.vtp

Runs under VMTK's own Python (3.12, `pip install vmtk`: see ../shared/TOOLCHAIN.md,
"Peers"); prints the seconds it took.
"""
import sys
import time

from vmtk import vmtkscripts


def main():
    reader = vmtkscripts.vmtkSurfaceReader()
    reader.InputFileName = sys.argv[1]
    reader.Execute()
    start = time.perf_counter()
    network = vmtkscripts.vmtkCenterlinesNetwork()
    network.Surface = reader.Surface
    network.Execute()
    seconds = time.perf_counter() - start
    writer = vmtkscripts.vmtkSurfaceWriter()
    writer.Surface = network.Centerlines
    writer.OutputFileName = sys.argv[2]
    writer.Execute()
    print("%.2f" % seconds)


if __name__ == "__main__":
    main()
