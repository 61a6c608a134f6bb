#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""kimimaro's TEASAR skeleton of a binary mask, for bench/realdata/aorta.py.

    KIMIMARO_PYTHON kimimaro_skeleton.py MASK.npz OUT.npz

Run in a virtual environment with `pip install kimimaro` (PyPI; it needs no VTK).
MASK.npz holds `mask` (x, y, z order) and `spacing`; OUT.npz gets `vertices` (world
units from the first voxel's centre), `edges` and `radius` (kimimaro's, per vertex); the seconds taken are printed.
"""
import sys
import time

import kimimaro
import numpy as np

data = np.load(sys.argv[1])
mask = np.asfortranarray(data["mask"].astype(np.uint32))
spacing = tuple(float(s) for s in data["spacing"])
start = time.perf_counter()
skeletons = kimimaro.skeletonize(
    mask,
    # kimimaro's documented defaults for neurons, scaled to this voxel: the invalidation
    # ball grows with the local radius (scale) plus a constant (const, world units).
    teasar_params={
        "scale": 1.5,
        "const": 3 * max(spacing),
        "pdrf_scale": 100000,
        "pdrf_exponent": 4,
    },
    anisotropy=spacing,
    dust_threshold=100,
    fix_branching=True,
    progress=False,
    parallel=1,
)
seconds = time.perf_counter() - start
skeleton = skeletons[1]
np.savez(sys.argv[2], vertices=skeleton.vertices, edges=skeleton.edges, radius=skeleton.radius)
print(seconds)
