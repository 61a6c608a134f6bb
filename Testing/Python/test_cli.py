# SPDX-License-Identifier: BSD-3-Clause
"""The centerlinevote command: outputs on good input, exit codes and messages on bad."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader

from conftest import SAMPLE


def run(*args):
    result = subprocess.run(
        [sys.executable, "-m", "centerlinevote", *args], capture_output=True, text=True, timeout=300
    )
    return result.returncode, result.stdout, result.stderr


def test_help_gives_units_and_defaults():
    code, out, _ = run("--help")
    assert code == 0
    for text in (
        "--accumulation-distance",
        "--voxel-size",
        "--confidence-threshold",
        "--dilation-radius",
        "--geodesic-step",
        "--orientation",
        "--threads",
        "--json",
        "--maps",
        "--png",
        "--geometry",
        "--sections",
        "--table",
        "input units",
        "default 0.5",
        "exit codes",
    ):
        assert text in out, text
    # Every parameter of the three filters has an option.
    from centerlinevote import parameters
    from centerlinevote.cli import FLAGS
    from centerlinevote.pipeline import snake_case

    for p in parameters.parameters():
        flag = FLAGS.get(p.name, ("--" + snake_case(p.name).replace("_", "-"),))[-1]
        assert flag in out, p.name


def test_each_option_says_its_default_once_and_what_an_automatic_one_is():
    """An option's help names its default once (not "(default 2; 0 keeps all).
    (default 2)"), and a default of 0 that stands for an estimate says what it is:
    "(default 0)" alone reads as a ray length of zero. The octaves are not a measure."""
    from centerlinevote import cli, parameters

    p = cli.parser()
    helps = {a.dest: a.help for a in p._actions}
    groups = {a.dest: g.title for g in p._action_groups for a in g._group_actions}
    for parameter in parameters.parameters():
        text = helps[parameter.name]
        assert text.lower().count("default") == 1, (parameter.name, text)
        if "0 (default)" in parameter.documentation:
            assert "0 (default)" in text, (parameter.name, text)
    assert "1.5 times the radius" in helps["AccumulationDistance"]
    assert "Accumulation Distance / 8" in helps["VoxelSize"]
    assert "measures" not in groups["NumberOfOctaves"], groups["NumberOfOctaves"]
    assert "measures" in groups["ComputeGeometry"], groups["ComputeGeometry"]


def test_writes_every_output(tmp_path):
    graph, maps, doc, png = (str(tmp_path / n) for n in ("g.vtp", "m.vti", "g.json", "p.png"))
    code, out, err = run(
        SAMPLE,
        "-o",
        graph,
        "-R",
        "8",
        "--maps",
        maps,
        "--json",
        doc,
        "--png",
        png,
        "--threads",
        "2",
    )
    assert code == 0, err
    assert "3 ends, 1 junctions" in out
    assert err == ""  # not a terminal: no progress bar, no VTK chatter
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(graph)
    reader.Update()
    assert reader.GetOutput().GetNumberOfLines() == 3
    image = vtkXMLImageDataReader()
    image.SetFileName(maps)
    image.Update()
    for name in ("Accumulation", "Confidence", "Radius"):
        assert image.GetOutput().GetPointData().GetArray(name) is not None, name
    with open(doc) as f:
        document = json.load(f)
    assert len(document["nodes"]) == reader.GetOutput().GetNumberOfPoints()
    assert len(document["branches"]) == 3
    assert document["parameters"]["accumulation_distance"] == 8
    assert all(abs(n["radius"] - 5) < 1.0 for n in document["nodes"] if n["degree"] == 2)
    # The preview is an image with something drawn on it, not a blank page.
    picture = vtkPNGReader()
    picture.SetFileName(png)
    picture.Update()
    pixels = numpy_support.vtk_to_numpy(picture.GetOutput().GetPointData().GetScalars())
    assert pixels.shape[0] == 1000 * 800
    assert pixels.std() > 10
    # The centerline is drawn in colour (radius map), the mesh in grey.
    rgb = pixels[:, :3].astype(int)
    coloured = (np.abs(rgb[:, 0] - rgb[:, 2]) > 60).sum()
    assert coloured > 500
    assert not [n for n in os.listdir(tmp_path) if n.startswith(".centerlinevote-")]


def test_estimates_the_accumulation_distance_when_not_given(tmp_path):
    code, out, err = run(SAMPLE, "-o", str(tmp_path / "g.vtp"))
    assert code == 0, err
    assert "3 ends, 1 junctions" in out
    assert "accumulation distance" in out
    code, again, err = run(
        SAMPLE, "-o", str(tmp_path / "g.vtp"), "-R", "0"
    )  # 0: estimated, as documented
    assert code == 0, err
    assert again.split("(")[1] == out.split("(")[1]


def test_the_octaves_graph_is_the_one_written_everywhere(tmp_path):
    # A trunk of radius 5 and a twig of radius 0.4: the twig is found at a finer
    # octave; the JSON and the summary describe the graph that -o writes.
    import shapes

    axis = [((0, 0, 0), (0, 0, 60), 5, 5), ((0, 0, 30), (24, 0, 30), 0.4, 0.4)]
    surface = str(tmp_path / "twig.off")
    shapes.write_off(shapes.tube_surface(axis, 0.25), surface)
    graph, doc = str(tmp_path / "g.vtp"), str(tmp_path / "g.json")
    code, out, err = run(surface, "-o", graph, "--json", doc)
    assert code == 0, err
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(graph)
    reader.Update()
    with open(doc) as f:
        document = json.load(f)
    points = reader.GetOutput().GetNumberOfPoints()
    assert len(document["nodes"]) == points
    assert "%d vertices" % points in out
    assert "3 ends, 1 junctions" in out
    octaves = document["parameters"]["octave_accumulation_distances"]
    assert len(octaves) >= 2 and octaves[1] == octaves[0] / 2
    assert "octaves at ray lengths %g, %g" % tuple(octaves[:2]) in out
    twig = [n for n in document["nodes"] if n["position"][0] > 7]
    assert len(twig) > 10 and all(abs(n["position"][2] - 30) < 0.2 for n in twig)
    # One octave: the twig is not held.
    code, one, err = run(surface, "-o", graph, "--octaves", "1")
    assert code == 0, err
    assert one != out


def test_every_parameter_reaches_the_filters(tmp_path):
    doc = str(tmp_path / "g.json")
    code, _, err = run(
        SAMPLE,
        "-o",
        str(tmp_path / "g.vtp"),
        "-R",
        "8",
        "--json",
        doc,
        "--spur-length",
        "3",
        "--gap-length",
        "1.5",
        "--branch-smoothing",
        "0",
        "--minimum-accumulation",
        "3",
        "--no-normal-smoothing",
        "--orientation",
        "inward",
    )
    assert code == 0, err
    with open(doc) as f:
        used = json.load(f)["parameters"]
    assert (used["spur_length"], used["gap_length"], used["branch_smoothing"]) == (3, 1.5, 0)
    assert (used["minimum_accumulation"], used["smooth_normals"], used["orientation_mode"]) == (
        3,
        False,
        0,
    )


def test_measures_with_sections_and_a_table(tmp_path):
    # The sample Y (arms of radius 5, 30 long, 120 degrees apart, a one-sided scan): its
    # branches measured, their sections arcs of radius 5, the angles 120 degrees.
    graph, doc, table = (str(tmp_path / n) for n in ("g.vtp", "g.json", "b.csv"))
    code, out, err = run(
        SAMPLE, "-o", graph, "-R", "8", "--sections", "--json", doc, "--table", table
    )
    assert code == 0, err
    assert "3 branches" in out  # the summary counts the graph, not the measured points
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(graph)
    reader.Update()
    measured = reader.GetOutput()
    pd = measured.GetPointData()
    for name in ("Curvature", "Torsion", "Abscissas", "ParallelTransportNormals"):
        assert pd.GetArray(name) is not None, name
    radius = numpy_support.vtk_to_numpy(pd.GetArray("CenterlineSectionRadius"))
    closed = numpy_support.vtk_to_numpy(pd.GetArray("CenterlineSectionClosed"))
    assert not closed.any()  # a one-sided scan has no closed section
    assert abs(np.median(radius) - 5) < 0.15
    with open(doc) as f:
        measures = json.load(f)["measures"]
    angles = sorted(a["angle"] for a in measures["junction_angles"])
    assert len(angles) == 3 and all(abs(a - 120) < 5 for a in angles), angles
    with open(table) as f:
        rows = f.read().splitlines()
    assert rows[0].split(",")[:4] == ["BranchId", "Length", "Chord", "Tortuosity"]
    assert len(rows) == 4
    lengths = [float(r.split(",")[1]) for r in rows[1:]]
    assert all(abs(length - 30) < 2 for length in lengths), lengths


@pytest.mark.parametrize(
    "content,name,code,message",
    [
        (None, "missing.off", 3, "no such file"),
        ("solid x\nendsolid x\n", "shape.abc", 3, "unknown format"),
        ("", "empty.xyz", 3, "no point in it"),
        ("1 2 3\n4 nan 6\n", "nan.xyz", 3, "line 2: value 2 is not finite"),
        ("x,y,z\n1,2,3\n4,5\n", "short.csv", 3, "line 3: expected 3 values"),
        ("1 1 1\n" * 40, "one-place.xyz", 4, "all at one place"),
        ("OFF\n3 1 0\n0 0 0\n1 0 0\n", "short.off", 3, "truncated"),
        ("", "empty.off", 3, "empty"),
        ("OFF\n2 0 0\n0 0 0\n1 0 0\n", "cloud.off", 4, "too few points to estimate"),
        ("NOFF\n3 0 0\n0 0 0 0 0 1\n9 0 0 1 0 0\n0 9 0 0 1 0\n", "sparse.off", 5, "no centerline"),
        ("ply\nformat ascii 1.0\nend_header\n", "other-format.off", 3, "not an OFF file"),
        ("OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "nan.off", 3, "non-finite"),
        ("OFF\n3 1 0\n1 1 1\n1 1 1\n1 1 1\n3 0 1 2\n", "one-point.off", 4, "no area"),
        ("NOFF\n2 0 0\n0 0 0 0 0 0\n1 0 0 0 0 0\n", "zero-normals.off", 4, "usable"),
    ],
)
def test_bad_input_gives_one_line_and_an_exit_code(tmp_path, content, name, code, message):
    path = tmp_path / name
    if content is not None:
        path.write_text(content)
    output = tmp_path / "out.vtp"
    got, out, err = run(str(path), "-o", str(output), "-R", "2")
    assert got == code, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("centerlinevote: error: "), err
    assert message in lines[0]
    assert "Traceback" not in err
    assert not output.exists()


def test_a_lidar_file_without_laspy_says_what_to_install(tmp_path):
    try:
        import laspy  # noqa: F401

        pytest.skip("laspy is installed here: the message is for machines without it")
    except ImportError:
        pass
    path = tmp_path / "scan.las"
    path.write_bytes(b"LASF" + bytes(400))
    got, _, err = run(str(path), "-o", str(tmp_path / "g.vtp"))
    assert got == 3, err
    assert "needs the Python package laspy" in err and "pip install" in err, err
    assert len(err.strip().splitlines()) == 1 and not (tmp_path / "g.vtp").exists()


@pytest.mark.parametrize("extension", ["las", "laz"])
def test_a_lidar_file_gives_the_sample_graph(tmp_path, extension):
    """With laspy (the [lidar] extra; CI runs this in the pip-installed venv)."""
    laspy = pytest.importorskip("laspy")
    if extension == "laz":
        pytest.importorskip("lazrs")
    from vtkmodules.vtkFiltersCore import vtkCellCenters

    from centerlinevote import read_surface

    centres = vtkCellCenters()
    centres.SetInputData(read_surface(SAMPLE))
    centres.Update()
    xyz = numpy_support.vtk_to_numpy(centres.GetOutput().GetPoints().GetData())
    header = laspy.LasHeader(point_format=3, version="1.4")
    header.scales = np.array([0.001, 0.001, 0.001])
    header.offsets = xyz.min(0)
    las = laspy.LasData(header)
    las.x, las.y, las.z = xyz[:, 0], xyz[:, 1], xyz[:, 2]
    path = str(tmp_path / ("scan." + extension))
    las.write(path)
    code, summary, err = run(path, "-o", str(tmp_path / "g.vtp"), "-R", "8")
    assert code == 0, err
    assert "3 branches, 3 ends, 1 junctions" in summary, summary


def point_list(surface, path, delimiter=" ", header=None):
    """The face centres of `surface` as a point list, without normals."""
    from vtkmodules.vtkFiltersCore import vtkCellCenters

    centres = vtkCellCenters()
    centres.SetInputData(surface)
    centres.Update()
    xyz = numpy_support.vtk_to_numpy(centres.GetOutput().GetPoints().GetData())
    with open(path, "w") as f:
        if header:
            f.write(header + "\n")
        for p in xyz:
            f.write(delimiter.join("%.9g" % v for v in p) + "\n")


@pytest.mark.parametrize("name,delimiter,header", [("y.xyz", " ", None), ("y.csv", ",", "X,Y,Z")])
def test_a_point_list_without_normals_gives_the_sample_graph(tmp_path, name, delimiter, header):
    from centerlinevote import read_surface

    path = str(tmp_path / name)
    point_list(read_surface(SAMPLE), path, delimiter, header)
    out = str(tmp_path / "g.vtp")
    code, summary, err = run(path, "-o", out, "-R", "8")
    assert code == 0, err
    assert "3 branches, 3 ends, 1 junctions" in summary, summary
    code, _, err = run(path, "-o", out, "-R", "8", "--orientation", "inward")
    assert code == 4 and "use the automatic orientation" in err, err


def y_mask(path, label=1, flat=False):
    """A Y of three tubes of radius 5, arms 30, voxelised at 1 (a mask), written by VTK."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkMetaImageWriter, vtkNIFTIImageWriter
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

    image = vtkImageData()
    image.SetDimensions(80, 74, 1 if flat else 16)
    image.SetOrigin(-40, -20, -7.5)
    z = np.array([0.0]) if flat else np.arange(16) - 7.5
    x, y, z = np.meshgrid(np.arange(80) - 40.0, np.arange(74) - 20.0, z, indexing="ij")
    p = np.stack([x, y, z], -1).reshape(-1, 3, order="F")
    inside = np.zeros(len(p), bool)
    for k in range(3):
        a = np.pi / 2 + 2 * np.pi * k / 3
        d = np.array([np.cos(a), np.sin(a), 0.0])
        t = np.clip(p @ d, 0, 30)
        inside |= np.linalg.norm(p - t[:, None] * d, axis=1) < 5
    values = numpy_support.numpy_to_vtk((inside * label).astype(np.uint8), deep=True)
    values.SetName("Mask")
    image.GetPointData().SetScalars(values)
    writer = {
        ".mha": vtkMetaImageWriter,
        ".nii": vtkNIFTIImageWriter,
        ".vti": vtkXMLImageDataWriter,
    }[os.path.splitext(path)[1]]()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.Write()


@pytest.mark.parametrize("name", ["y.mha", "y.vti", "y.nii"])
def test_a_segmentation_image_gives_its_graph(tmp_path, name):
    path = str(tmp_path / name)
    y_mask(path, label=3)
    out = str(tmp_path / "g.vtp")
    code, summary, err = run(path, "-o", out, "--png", str(tmp_path / "p.png"))
    assert code == 0, err
    assert "3 branches, 3 ends, 1 junctions" in summary, summary
    code, summary, err = run(path, "-o", out, "--label", "3")
    assert code == 0 and "3 branches, 3 ends, 1 junctions" in summary, err + summary
    code, _, err = run(path, "-o", out, "--label", "2")
    assert code == 4 and "no voxel of label 2 (the values run from 0 to 3)" in err, err
    assert len(err.strip().splitlines()) == 1


def test_a_2d_image_is_refused(tmp_path):
    path = str(tmp_path / "flat.vti")
    y_mask(path, flat=True)
    code, _, err = run(path, "-o", str(tmp_path / "g.vtp"))
    assert code == 4 and "is 2D (80 x 74 x 1 voxels)" in err, err
    assert len(err.strip().splitlines()) == 1 and not (tmp_path / "g.vtp").exists()


def test_bad_parameters_are_usage_errors(tmp_path):
    for args in (
        ["-t", "1.5"],
        ["-R", "-1"],
        ["--spur-length", "101"],
        ["--threads", "0"],
        ["--orientation", "up"],
    ):
        code, _, err = run(SAMPLE, "-o", str(tmp_path / "g.vtp"), *args)
        assert code == 2, args
        assert "Traceback" not in err
    code, _, err = run(SAMPLE, "-o", str(tmp_path / "g.txt"))
    assert code == 2 and ".vtp" in err


def test_memory_guard_is_an_error_not_a_crash(tmp_path):
    code, _, err = run(SAMPLE, "-o", str(tmp_path / "g.vtp"), "-R", "8", "--voxel-size", "0.005")
    assert code == 4
    # Refused before the normal fitting (the probe's blocks are over the guard), with a
    # voxel size extrapolated from the rays walked when the count stopped.
    assert "MaximumNumberOfVoxels" in err and "raise VoxelSize to about " in err


def test_progress_bar_on_a_terminal_only(tmp_path):
    import pty

    leader, follower = pty.openpty()
    process = subprocess.Popen(
        [sys.executable, "-m", "centerlinevote", SAMPLE, "-o", str(tmp_path / "g.vtp"), "-R", "8"],
        stdout=subprocess.PIPE,
        stderr=follower,
    )
    os.close(follower)
    out, _ = process.communicate(timeout=300)
    seen = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:
            break
        if not chunk:
            break
        seen += chunk
    os.close(leader)
    assert process.returncode == 0
    assert b"centerline [" in seen and b"100%" in seen
    assert b"centerline [" not in out  # stdout is a pipe: no bar there


def test_version():
    from centerlinevote import __version__

    code, out, _ = run("--version")
    assert code == 0 and out.strip() == "centerlinevote " + __version__


@pytest.mark.parametrize(
    "outputs,message",
    [
        (["-o", "{input}"], "is the input"),
        (["-o", "{tmp}/g.vtp", "--json", "{tmp}/g.vtp"], "name the same file"),
        (["-o", "{tmp}/g.vtp", "--json", "{tmp}/g.vtp.txt"], "writes a .json file"),
        (["-o", "{tmp}/g.vtp", "--maps", "{tmp}/maps.vtp"], "writes a .vti file"),
        (["-o", "{tmp}/g.vtp", "--png", "/proc/preview.png"], "cannot write /proc/preview.png"),
        (["-o", "/proc/g.vtp"], "cannot write /proc/g.vtp"),
        (["-o", "{tmp}/folder.vtp"], "is a folder"),
    ],
)
def test_outputs_are_checked_before_any_work(tmp_path, outputs, message):
    import shutil

    given = tmp_path / "input.off"
    shutil.copy(SAMPLE, given)
    (tmp_path / "folder.vtp").mkdir()
    keep = tmp_path / "g.vtp"
    keep.write_text("an earlier result")
    args = [a.format(input=given, tmp=tmp_path) for a in outputs]
    code, _, err = run(str(given), *args, "-R", "8")
    assert code == 2, err
    assert message in err and "Traceback" not in err
    assert given.read_bytes() == open(SAMPLE, "rb").read()
    assert keep.read_text() == "an earlier result"
    assert not [n for n in os.listdir(tmp_path) if n.startswith(".centerlinevote-")]


def test_a_failed_write_changes_no_file(tmp_path, monkeypatch, capsys):
    """All outputs or none: the maps fail to write, the existing graph stays as it was."""
    from centerlinevote import cli

    keep = tmp_path / "g.vtp"
    keep.write_text("an earlier result")
    writer = cli.vtk_writer

    def failing(writer_class, data, path):
        if path.endswith(".vti"):

            def fail(temporary):
                raise OSError(28, "No space left on device")

            return fail
        return writer(writer_class, data, path)

    monkeypatch.setattr(cli, "vtk_writer", failing)
    code = cli.main([SAMPLE, "-o", str(keep), "--maps", str(tmp_path / "m.vti"), "-R", "8", "-q"])
    assert code == cli.EXIT_WRITE
    assert "no file was changed" in capsys.readouterr().err
    assert keep.read_text() == "an earlier result"
    assert sorted(os.listdir(tmp_path)) == ["g.vtp"]


def test_a_folder_or_an_empty_file_as_input_is_one_clear_line(tmp_path):
    code, _, err = run(str(tmp_path), "-o", str(tmp_path / "g.vtp"))
    assert code == 3 and "is a folder" in err and len(err.strip().splitlines()) == 1
    empty = tmp_path / "empty.vtp"
    empty.write_text("")
    code, _, err = run(str(empty), "-o", str(tmp_path / "g.vtp"))
    assert code == 3, err
    assert len(err.strip().splitlines()) == 1 and "\x1b[" not in err, err


@pytest.mark.parametrize("signal_name", ["SIGINT", "SIGTERM"])
def test_an_interrupt_stops_the_run_and_changes_no_file(tmp_path, signal_name):
    import signal
    import time

    keep = tmp_path / "g.vtp"
    keep.write_text("an earlier result")
    # A run of a minute (several under the sanitizers): a thousand rays per voxel face
    # of 0.4.
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "centerlinevote",
            SAMPLE,
            "-o",
            str(keep),
            "-R",
            "8",
            "--sampling-density",
            "1000",
            "--voxel-size",
            "0.4",
            "--threads",
            "1",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    # Into the run's long stage (the normal fitting, in batches), as in a release build at
    # any time past its first second: under the sanitizers everything runs 4 to 5 times
    # slower, and at 3 s the signal met the end of the samples' locator build (one call,
    # about 0.5 s here and 2.5 s there, that nothing can interrupt).
    time.sleep(6)
    sent = time.perf_counter()
    process.send_signal(getattr(signal, signal_name))
    _, err = process.communicate(timeout=30)
    assert time.perf_counter() - sent < 2, "the run went on after the signal"
    assert process.returncode == 130, err
    assert "interrupted" in err and "Traceback" not in err
    assert keep.read_text() == "an earlier result"
    assert sorted(os.listdir(tmp_path)) == ["g.vtp"]


def test_maps_of_a_grid_held_in_blocks_are_written_as_an_image(tmp_path):
    """Over --max-voxels the maps are held in blocks (field data): --maps writes
    them as point data all the same, every few voxels so as to fit the guard, and
    says so. A thin pipe along the diagonal of its box: few blocks, a large grid."""
    import shapes

    path = str(tmp_path / "diagonal.off")
    shapes.write_off(
        shapes.tube_surface([((0.0, 0.0, 0.0), (80.0, 80.0, 80.0), 3.0, 3.0)], 0.6), path
    )
    maps = str(tmp_path / "m.vti")
    code, out, err = run(
        path, "-o", str(tmp_path / "g.vtp"), "-R", "5", "--max-voxels", "1000000", "--maps", maps
    )
    assert code == 0, err
    assert "every 2 voxels" in err, err
    image = vtkXMLImageDataReader()
    image.SetFileName(maps)
    image.Update()
    got = image.GetOutput()
    assert 0 < got.GetNumberOfPoints() <= 1000000
    for name in ("Accumulation", "Confidence", "Radius"):
        assert got.GetPointData().GetArray(name) is not None, name
    assert got.GetPointData().GetArray("Accumulation").GetRange()[1] > 10
    assert got.GetFieldData().GetArray("AccumulationBlocks") is None


def test_a_grid_too_large_gets_advice_that_works(tmp_path):
    """Two tubes 1e6 apart: held in blocks, both found; under a smaller guard, the
    errors name what to set, and the value suggested works."""
    import re

    import shapes
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersCore import vtkAppendPolyData
    from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter

    tube = shapes.tube_surface(shapes.straight(1.0, 10.0), 0.3)
    move = vtkTransform()
    move.Translate(1e6, 0, 0)
    moved = vtkTransformPolyDataFilter()
    moved.SetTransform(move)
    moved.SetInputData(tube)
    both = vtkAppendPolyData()
    both.AddInputData(tube)
    both.AddInputConnection(moved.GetOutputPort())
    both.Update()
    path = str(tmp_path / "far.off")
    shapes.write_off(both.GetOutput(), path)
    out = str(tmp_path / "g.vtp")
    # Without -R the ray length comes from the walls (1.5 radii), not the extent; the
    # grid (5e6 voxels long: 1.6e10 voxels, past 2^32) is held in the few blocks its rays cross.
    code, summary, err = run(path, "-o", out)
    assert code == 0, err
    assert "2 branches, 4 ends" in summary, summary
    code, _, err = run(path, "-o", out, "--max-voxels", "1000000")
    assert code == 4 and "the estimated AccumulationDistance / 8" in err, err
    voxel = re.search(r"raise VoxelSize to at least ([0-9.e+-]+)", err).group(1)
    code, summary, err = run(path, "-o", out, "--max-voxels", "1000000", "--voxel-size", voxel)
    assert code == 0, err
    assert "4 ends" in summary


def test_a_python_without_vtk_gets_one_line_naming_the_python_to_use(tmp_path):
    # -S: without the site folders, where Debian's VTK is; the package still on PYTHONPATH.
    result = subprocess.run(
        [sys.executable, "-S", "-m", "centerlinevote", SAMPLE, "-o", str(tmp_path / "g.vtp")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 7, result.stderr
    lines = result.stderr.strip().splitlines()
    assert (
        len(lines) == 1 and "cannot import VTK" in lines[0] and "--system-site-packages" in lines[0]
    )


def test_the_previews_colours_span_most_radii_not_an_outlier():
    # A neuron's cell body is one vertex of radius 20 times its neurites': a range
    # from the smallest to the largest radius drew every neurite in one colour.
    from centerlinevote.preview import colour_range

    radii = np.concatenate([np.linspace(30, 60, 400), [683.0]])
    low, high = colour_range(radii)
    assert low <= 31 and 59 <= high <= 61
    assert colour_range(np.array([2.0, 2.0])) == (2.0, 3.0)  # one value: a range still
    assert colour_range(np.array([])) == (0.0, 1.0)
    # Few vertices: each counts, the whole range.
    assert colour_range(np.array([1.0, 2.0, 9.0])) == (1.0, 9.0)
