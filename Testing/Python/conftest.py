# SPDX-License-Identifier: BSD-3-Clause
"""Shared fixtures: the sample surface and a work folder."""
import os

import pytest

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data")
TEST_DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data")
SAMPLE = os.path.join(DATA, "y-branch-partial.off")


@pytest.fixture
def sample_path():
    return SAMPLE


@pytest.fixture
def sample():
    import centerlinevote

    return centerlinevote.read_surface(SAMPLE)
