# SPDX-License-Identifier: BSD-3-Clause
"""A fast subset of bench/accuracy with its pass thresholds (p95 <= 0.25 radius,
cover >= 0.95, exact components, ends and junctions, radius error <= 0.10)."""
import importlib.util
import os

import pytest

BENCH = os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench", "accuracy", "run.py"
)
spec = importlib.util.spec_from_file_location("accuracy_bench", BENCH)
bench = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bench)

CASES = [
    ("Y", "arc 126"),
    ("Y", "30% holes"),
    ("Y", "20% reversed"),
    ("loop", "one-sided"),
    ("straight", "decimated 5%"),
    ("bent", "decimated 5%"),
    ("bent", "arc 90"),
    ("helix", "arc 126"),
    ("tree", "one-sided"),
    ("straight", "metres"),
    ("helix", "arc 90"),
    ("loop", "30% holes"),
]

# Noisy one-sided point clouds with other noise than the benchmark's. Each failed
# while a ray could vote for the voxel it starts in (its count never rising above
# that): such rays, where noise turned the normals, put confident voxels on the
# surface and the graph's ends ran out to it (p95 0.57, 0.59, 0.48 radius).
# The tree with seed 23 failed while a junction moved no further than two bands:
# its piece lay past that in the crotch of the second fork (p95 0.29).
CLOUDS = [("straight", 13), ("bent", 11), ("bent", 12), ("tree", 23)]


@pytest.mark.parametrize("shape,variant", CASES)
def test_case_passes(shape, variant):
    surface, truth, view = bench.shape_case(shape)
    for name, data, scale in bench.variants(surface, truth, view):
        if name == variant:
            score = bench.run_case(data, truth, scale)
            assert bench.passes(score, truth), score
            return
    pytest.fail("no variant " + variant)


@pytest.mark.parametrize("shape,seed", CLOUDS)
def test_noisy_cloud_passes(shape, seed):
    surface, truth, view = bench.shape_case(shape)
    cloud = bench.noisy_cloud(surface, truth, view, seed)
    score = bench.run_case(cloud, truth, 1.0)
    assert bench.passes(score, truth), score
