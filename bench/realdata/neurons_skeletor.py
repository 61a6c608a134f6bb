#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""navis' example neurons through skeletor 1.7, scored as bench/realdata/neurons.py
scores CenterlineVote (the same lines: swc.py), for the README's side-by-side.

    python3 -m venv /tmp/navis && /tmp/navis/bin/pip install navis skeletor
    /tmp/navis/bin/python bench/realdata/neurons_skeletor.py NAVIS_DATA

skeletor's recipe for a mesh (its documentation's): fix_mesh, by_wavefront (one
wave, step 1), clean_up. It needs no VTK, so it runs in navis' own environment.
Time is skeletor's; peak memory is the whole process's before the scoring (the
imports included), one cell
per process. Appends to bench/results/neurons.md.
"""
import glob
import os
import resource
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import swc  # noqa: E402  (the scores, shared with neurons.py)


def one(data, name):
    """One cell, in this process: prints its row."""
    import numpy as np
    import skeletor
    import trimesh

    start = time.time()
    obj = os.path.join(data, "obj", name + ".obj")
    mesh = trimesh.load(obj, process=True)
    mesh = skeletor.pre.fix_mesh(mesh, remove_disconnected=0, inplace=False)
    skeleton = skeletor.skeletonize.by_wavefront(mesh, waves=1, step_size=1, progress=False)
    skeleton = skeletor.post.clean_up(skeleton, mesh)
    seconds = time.time() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # (before the scoring)
    points = np.asarray(skeleton.vertices, float)
    edges = [(int(a), int(b)) for a, b in skeleton.edges]
    xyz, radius, parent = swc.read_swc(os.path.join(data, "swc", name + ".swc"))
    s = swc.score(points, edges, xyz, radius, parent, swc.median_edge(obj))
    vertices = sum(1 for l in open(obj) if l.startswith("v "))
    print(
        "| %s | %d | %s | %d | %.1f | %.0f |"
        % (
            name,
            vertices,
            swc.cells(s),
            len(points),
            seconds,
            peak,
        )
    )


def main():
    data = sys.argv[1]
    rows = [
        "| cell | mesh vertices | %s | vertices | seconds | peak MB |" % swc.COLUMNS,
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for obj in sorted(glob.glob(os.path.join(data, "obj", "*.obj"))):
        name = os.path.splitext(os.path.basename(obj))[0]
        run = subprocess.run(
            [sys.executable, __file__, data, "--cell", name], capture_output=True, text=True
        )
        row = run.stdout.strip().splitlines()[-1:] if run.returncode == 0 else []
        rows.append(row[0] if row else "| %s | failed: %s |" % (name, run.stderr.strip()[-200:]))
        print(rows[-1], flush=True)
    with open(os.path.join(ROOT, "bench", "results", "neurons.md"), "a") as f:
        f.write("\n## skeletor 1.7 (by_wavefront, waves 1)\n\n%s\n" % "\n".join(rows))


if __name__ == "__main__":
    if "--cell" in sys.argv:
        one(sys.argv[1], sys.argv[sys.argv.index("--cell") + 1])
    else:
        main()
