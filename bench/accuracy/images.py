#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Segmentation images: bench/accuracy's shapes voxelised, CenterlineVote and kimimaro side by side.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/accuracy/images.py \
        [--kimimaro KIMIMARO_PYTHON]

Each shape of bench/accuracy/run.py (but the thin tree, whose thinnest twig would need
a grid of 10^8 voxels at this resolution) is voxelised as a binary mask: a voxel is
inside when its centre is within the radius of the true axis; voxels of a fifth of the
thinnest radius, so a tube of radius r is 10 r / r_min voxels across. CenterlineVote's
composite takes the image at its defaults (the surface found by VTK's flying edges,
the ray length and voxel estimated); with --kimimaro (the Python of a venv with
`pip install kimimaro`), kimimaro's TEASAR skeleton of the same mask
(bench/realdata/kimimaro_skeleton.py). Both are scored as bench/accuracy/run.py
scores a graph (p95 and cover in local radii, components, ends, junctions; radius
error from kimimaro's own radii) and pass by its criteria. Writes
bench/results/images.md.
"""
import argparse
import os
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData

import centerlinevote as cv

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "..", "results")
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "realdata"))
import aorta  # noqa: E402  (kimimaro_of_mask)
import run as accuracy  # noqa: E402  (shapes, truth, score, passes)

SHAPES = ["straight", "bent", "helix", "Y", "tree", "loop"]


def voxelise(truth, voxel):
    """The binary mask of the tubes around `truth`'s axis, as a vtkImageData (unsigned char)."""
    r = np.maximum(truth.ra, truth.rb).max()
    low = np.minimum(truth.a, truth.b).min(axis=0) - r - 2 * voxel
    high = np.maximum(truth.a, truth.b).max(axis=0) + r + 2 * voxel
    dims = np.ceil((high - low) / voxel).astype(int) + 1
    axes = [low[k] + voxel * np.arange(dims[k]) for k in range(3)]
    z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")  # VTK order: x fastest
    p = np.stack([x.ravel(), y.ravel(), z.ravel()], -1)
    inside = np.zeros(len(p), bool)
    for a, b, ra, rb in zip(truth.a, truth.b, truth.ra, truth.rb):
        d = b - a
        t = np.clip((p - a) @ d / (d @ d), 0, 1)
        dist = np.linalg.norm(p - (a + t[:, None] * d), axis=1)
        inside |= dist <= ra + t * (rb - ra)
    image = vtkImageData()
    image.SetDimensions(*dims)
    image.SetSpacing(voxel, voxel, voxel)
    image.SetOrigin(*low)
    scalars = numpy_to_vtk(inside.astype(np.uint8), deep=True)
    scalars.SetName("mask")
    image.GetPointData().SetScalars(scalars)
    return image, inside.reshape(dims[::-1])


def kimimaro_graph(python, image, mask):
    """kimimaro's skeleton of `mask` (z, y, x) as a polydata with a Radius array, and its seconds."""
    return aorta.kimimaro_of_mask(python, np.transpose(mask, (2, 1, 0)), image)


def row(shape, voxels, who, s, truth, seconds):
    return (
        f"| {shape} | {voxels:,} | {who} | {s['p95']:.2f} | {s['cover']:.2f} | "
        f"{s['comp']}/{truth.components} | {s['ends']}/{truth.ends} | "
        f"{s['junc']}/{truth.junctions} | {s['radius']:.2f} | {seconds:.1f} | "
        + ("pass" if accuracy.passes(s, truth) else "**fail**")
        + " |"
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kimimaro", help="the Python of a venv with kimimaro")
    args = parser.parse_args()
    lines = [
        "# Segmentation images: bench/accuracy's shapes as binary masks",
        "",
        "`bench/accuracy/images.py"
        + (" --kimimaro" if args.kimimaro else "")
        + "`: voxels of a fifth of the thinnest radius; CenterlineVote at its defaults"
        " on the image, kimimaro's TEASAR skeleton of the same mask; scored and passed"
        " as bench/accuracy/run.py does.",
        "",
        "| shape | voxels | who | p95 | cover | comp | ends | junc | radius err | seconds | |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name in SHAPES:
        make, _ = accuracy.SHAPES[name]
        truth = accuracy.Truth(make())
        thinnest = float(min(truth.ra.min(), truth.rb.min()))
        image, mask = voxelise(truth, thinnest / 5)
        voxels = int(np.prod(image.GetDimensions()))
        start = time.perf_counter()
        graph, _, _ = cv.extract_centerline(image)
        seconds = time.perf_counter() - start
        s = accuracy.score(graph, truth, 1.0)
        lines.append(row(name, voxels, "CenterlineVote", s, truth, seconds))
        print(lines[-1], flush=True)
        if args.kimimaro:
            skeleton, seconds = kimimaro_graph(args.kimimaro, image, mask)
            s = accuracy.score(skeleton, truth, 1.0)
            lines.append(row(name, voxels, "kimimaro", s, truth, seconds))
            print(lines[-1], flush=True)
    with open(os.path.join(RESULTS, "images.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
