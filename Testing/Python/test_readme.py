# SPDX-License-Identifier: BSD-3-Clause
"""The README's Python example runs as written: on a pipe, and on a bad input it
stops with the filters' message (not an AttributeError)."""
import os
import re
import subprocess
import sys

import shapes

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def example():
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    section = text[text.index("## Python") :]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def run_in(folder):
    script = example() + "\nprint(len(vertices), float(radius.mean()))\n"
    env = dict(os.environ)
    paths = env.get("PYTHONPATH", "").split(os.pathsep)
    env["PYTHONPATH"] = os.pathsep.join(os.path.abspath(p) for p in paths if p)
    return subprocess.run(
        [sys.executable, "-c", script],
        cwd=folder,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_the_readme_python_example_runs_on_a_pipe(tmp_path):
    from vtkmodules.vtkIOGeometry import vtkSTLWriter

    writer = vtkSTLWriter()
    writer.SetInputData(shapes.tube_surface(shapes.straight(5.0, 60.0), 0.8))
    writer.SetFileName(str(tmp_path / "pipe.stl"))
    writer.Write()
    result = run_in(tmp_path)
    assert result.returncode == 0, result.stderr
    count, radius = result.stdout.split()
    assert int(count) > 10 and abs(float(radius) - 5) < 0.5


def test_the_readme_python_example_stops_with_the_message_on_bad_input(tmp_path):
    (tmp_path / "pipe.stl").write_text("solid empty\nendsolid empty\n")
    result = run_in(tmp_path)
    assert result.returncode == 1
    assert "AttributeError" not in result.stderr and "Traceback" not in result.stderr, result.stderr
    assert result.stderr.strip(), "no message"
