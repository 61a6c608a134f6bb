#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Generate the sample shapes of Data/ (deterministic).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Data/generate_samples.py

y-branch-partial.off: a Y of three tubes of radius 5 and arm length 30 (arms in
the plane z = 0, from the origin, at 90, 210 and 330 degrees), as a scanner
looking down the z axis sees it: only the faces turned towards +z, with vertex
noise of 2% of the radius. Its centerline is the three segments from the origin.
"""
import os
import sys

# The test shapes live with the tests (Testing/Python/shapes.py), not in the package.
sys.path.insert(
    0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Testing", "Python")
)
import shapes  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
RADIUS, ARM, EDGE = 5.0, 30.0, 0.6


def main():
    surface = shapes.tube_surface(shapes.y_branch(RADIUS, ARM), EDGE)
    scan = shapes.add_noise(shapes.one_sided(surface, (0, 0, 1)), 0.02 * RADIUS)
    path = os.path.join(HERE, "y-branch-partial.off")
    shapes.write_off(
        scan, path, "One-sided noisy scan of a Y of tubes, radius 5, arms 30: " "see Data/README.md"
    )
    print(
        "wrote %s: %d vertices, %d faces"
        % (path, scan.GetNumberOfPoints(), scan.GetNumberOfPolys())
    )


if __name__ == "__main__":
    main()
