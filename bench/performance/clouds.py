#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Dense point clouds: time and memory against the number of points, at a fixed shape.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/performance/clouds.py \
        [--points 1e6,4e6,16e6] [--bare]

The cloud is one side of a tube (a half cylinder of radius 1 and length 10, the
scanned side of a pipe), its points uniform over it with 1% of the radius of noise
along the normal, written as a VTK XML PolyData with or without (`--bare`) its
normals. Each size runs the CLI once, on all cores, at its defaults (the ray length
and the voxel found by the automatic estimate). Reported: the wall time, the time per
million points, the peak resident memory beyond the cloud's own (the process's peak
minus what it held once the cloud was read), and how far the graph is from the axis.
Writes bench/results/clouds.md and clouds.json.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "..", "results")
ROOT = os.path.join(HERE, "..", "..")
RADIUS, LENGTH, NOISE = 1.0, 10.0, 0.01


def half_tube(n, bare, path, seed=1):
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    rng = np.random.default_rng(seed)
    a = rng.uniform(0, np.pi, n)
    z = rng.uniform(0, LENGTH, n)
    normal = np.stack([np.cos(a), np.sin(a), np.zeros(n)], -1)
    r = RADIUS + NOISE * rng.standard_normal(n)
    xyz = np.stack([r * np.cos(a), r * np.sin(a), z], -1)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(xyz, deep=True))
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    if not bare:
        normals = numpy_to_vtk(normal.astype(np.float32), deep=True)
        normals.SetName("Normals")
        cloud.GetPointData().SetNormals(normals)
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(cloud)
    writer.SetFileName(path)
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    writer.Write()


def axis_error(path):
    """The largest distance of a graph vertex to the axis (the z axis), and its extent along it."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    graph = reader.GetOutput()
    if graph.GetNumberOfPoints() == 0:
        return None, None, 0
    p = vtk_to_numpy(graph.GetPoints().GetData())
    return (
        float(np.hypot(p[:, 0], p[:, 1]).max()),
        float(np.ptp(p[:, 2])),
        graph.GetNumberOfPoints(),
    )


def run(n, bare, folder):
    cloud = os.path.join(folder, f"cloud-{n}.vtp")
    half_tube(n, bare, cloud)
    out = os.path.join(folder, f"graph-{n}.vtp")
    stats = os.path.join(folder, f"graph-{n}.json")
    cli = os.path.join(ROOT, "build", "bin", "centerlinevote")
    # The cloud's own memory: what a process holds once it has read it (and imported VTK).
    read = (
        "import sys,resource;from vtkmodules.vtkIOXML import vtkXMLPolyDataReader as R;"
        "r=R();r.SetFileName(sys.argv[1]);r.Update();"
        "print(open('/proc/self/status').read().split('VmHWM:')[1].split()[0])"
    )
    base_kib = int(
        subprocess.run(
            [sys.executable, "-c", read, cloud], capture_output=True, text=True, check=True
        ).stdout
    )
    t = time.perf_counter()
    proc = subprocess.run(
        ["/usr/bin/time", "-f", "%M", cli, cloud, "-o", out, "-q", "--json", stats],
        capture_output=True,
        text=True,
    )
    wall = time.perf_counter() - t
    peak_kib = int(proc.stderr.strip().splitlines()[-1])
    row = {"points": n, "bare": bare, "seconds": wall, "exit": proc.returncode}
    row["us_per_point"] = 1e6 * wall / n
    row["peak_mib"] = peak_kib / 1024
    row["bytes_per_point_beyond_input"] = (peak_kib - base_kib) * 1024 / n
    if proc.returncode == 0:
        row["max_off_axis"], row["extent"], row["vertices"] = axis_error(out)
    else:
        row["error"] = proc.stderr.strip().splitlines()[:-1][-1:]
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", default="1e6,4e6,16e6")
    parser.add_argument("--bare", action="store_true", help="clouds without normals")
    parser.add_argument("--folder", help="where to keep the clouds (default: a temporary one)")
    args = parser.parse_args()
    sizes = [int(float(s)) for s in args.points.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.folder or tmp
        for n in sizes:
            row = run(n, args.bare, folder)
            print(json.dumps(row), flush=True)
            rows.append(row)
    name = "clouds-bare" if args.bare else "clouds"
    with open(os.path.join(RESULTS, name + ".json"), "w") as f:
        json.dump(rows, f, indent=1)
    first = rows[0]
    lines = [
        f"# Dense clouds: a half tube (radius {RADIUS}, length {LENGTH}, noise {NOISE}), "
        + ("normals thrown away" if args.bare else "with its normals"),
        "",
        "`bench/performance/clouds.py"
        + (" --bare" if args.bare else "")
        + "`, CLI at its defaults, all cores.",
        "",
        "| points | exit | seconds | us per point | per-point cost / first | peak MiB | bytes per point beyond the cloud | max off axis | vertices |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['points']:,} | {r['exit']} | {r['seconds']:.1f} | {r['us_per_point']:.2f} | "
            f"{r['us_per_point'] / first['us_per_point']:.2f} | {r['peak_mib']:.0f} | "
            f"{r['bytes_per_point_beyond_input']:.0f} | {r.get('max_off_axis') or float('nan'):.3f} | {r.get('vertices', 0)} |"
        )
    with open(os.path.join(RESULTS, name + ".md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
