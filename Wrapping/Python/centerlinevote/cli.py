# SPDX-License-Identifier: BSD-3-Clause
"""The centerlinevote command: the centerline graph of a tubular surface scan."""
import argparse
import json
import os
import sys
import tempfile

EXIT_OK = 0
EXIT_USAGE = 2  # argparse's own
EXIT_INPUT = 3  # the input file cannot be used
EXIT_FAILED = 4  # the method refused the input or the parameters
EXIT_EMPTY = 5  # it ran, but found no centerline

ORIENTATIONS = {"inward": 0, "outward": 1, "automatic": 2}

EPILOG = """\
lengths are in the units of the input file. Output: a VTK PolyData (.vtp) whose
points are the graph vertices (point data Radius, Confidence, Degree) and whose
lines are its branches (cell data BranchId, Length).

exit codes: 0 done, 2 bad arguments, 3 input file missing or unreadable,
4 the input or the parameters were refused (the message says why),
5 no centerline found.
"""


def positive(text):
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError("must be > 0, not %s" % text)
    return value


def non_negative(text):
    value = float(text)
    if not value >= 0:
        raise argparse.ArgumentTypeError("must be >= 0, not %s" % text)
    return value


def unit_interval(text):
    value = float(text)
    if not 0 <= value <= 1:
        raise argparse.ArgumentTypeError("must be in [0, 1], not %s" % text)
    return value


def thread_count(text):
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError("must be at least 1, not %s" % text)
    return value


def parser():
    p = argparse.ArgumentParser(
        prog="centerlinevote",
        description="Extract the centerline graph of a tubular shape (pipe, hose, branch, "
        "vessel) from a surface mesh or an oriented point cloud, including partial, noisy, "
        "open scans, by confidence vote in a normal accumulation map.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("input", metavar="INPUT", help="mesh or oriented point cloud: OFF, PLY, STL, OBJ, VTP or VTK")
    p.add_argument("-o", "--output", metavar="OUTPUT.vtp", required=True, help="the centerline graph (VTK XML PolyData)")
    g = p.add_argument_group("method parameters (lengths in input units)")
    g.add_argument("-R", "--accumulation-distance", type=positive, default=0.0, metavar="LENGTH",
                   help="ray length: larger than the radius of the widest tube "
                   "(default: estimated from the data, printed; set it for real work)")
    g.add_argument("--voxel-size", type=non_negative, default=0.0, metavar="LENGTH",
                   help="voxel edge (default 0: accumulation distance / 8)")
    g.add_argument("--sampling-density", type=positive, default=4.0, metavar="N",
                   help="rays per voxel face area of surface (default 4; point clouds: one per point)")
    g.add_argument("--normal-smoothing-radius", type=non_negative, default=0.0, metavar="LENGTH",
                   help="radius of the quadric fitted to the ray origins around each ray for its "
                   "normal, against scan noise (default 0: 0.18 x the accumulation distance)")
    g.add_argument("--no-normal-smoothing", action="store_true",
                   help="use the face (or point) normals as they are")
    g.add_argument("--orientation", choices=sorted(ORIENTATIONS), default="automatic",
                   help="which way the normals point (default automatic: decided for every ray)")
    g.add_argument("-t", "--confidence-threshold", type=unit_interval, default=0.5, metavar="T",
                   help="confidence of the axis voxels, in [0, 1] (default 0.5)")
    g.add_argument("--dilation-radius", type=non_negative, default=0.0, metavar="LENGTH",
                   help="dilation of the confident voxels (default 0: 2 voxels)")
    g.add_argument("-g", "--geodesic-step", type=non_negative, default=0.0, metavar="LENGTH",
                   help="width of the geodesic bands, about the vertex spacing (default 0: 3 voxels)")
    g.add_argument("--minimum-component-size", type=int, default=8, metavar="N",
                   help="drop parts with fewer confident voxels (default 8)")
    g.add_argument("--max-voxels", type=int, default=1 << 28, metavar="N",
                   help="memory guard: the most voxels the maps hold (default 268435456, 1 GiB); "
                        "a larger grid is held in blocks where rays go")
    o = p.add_argument_group("more outputs")
    o.add_argument("--json", metavar="FILE", help="the graph as JSON: nodes, edges, branches, radii")
    o.add_argument("--maps", metavar="FILE.vti", help="the accumulation, confidence and radius images")
    o.add_argument("--png", metavar="FILE", help="a preview: the surface, and the centerline as tubes coloured by radius")
    p.add_argument("--threads", type=thread_count, metavar="N", help="threads to use (default: all cores)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar and no summary")
    return p


class Progress:
    """A one-line progress bar on a terminal; nothing otherwise."""

    def __init__(self, enabled):
        self.enabled = enabled and sys.stderr.isatty()
        self.shown = -1

    def __call__(self, caller, event):
        if not self.enabled:
            return
        percent = int(100 * caller.GetProgress())
        if percent != self.shown:
            self.shown = percent
            bar = "#" * (percent // 4)
            sys.stderr.write("\rcenterline [%-25s] %3d%%" % (bar, percent))
            sys.stderr.flush()

    def close(self):
        if self.enabled and self.shown >= 0:
            sys.stderr.write("\n")


def write_atomically(path, write):
    """Call write(temporary path), then move it to path: a failed run leaves no half file."""
    directory = os.path.dirname(os.path.abspath(path))
    suffix = os.path.splitext(path)[1]
    handle, temporary = tempfile.mkstemp(prefix=".centerlinevote-", suffix=suffix, dir=directory)
    os.close(handle)
    try:
        write(temporary)
        # mkstemp makes the file private; give it the permissions of a normal file.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def write_vtk(writer_class, data, path):
    def write(temporary):
        writer = writer_class()
        writer.SetFileName(temporary)
        writer.SetInputData(data)
        writer.SetDataModeToAppended()
        writer.SetCompressorTypeToZLib()
        if writer.Write() != 1:
            raise OSError("cannot write %s" % path)

    write_atomically(path, write)


def fail(code, message):
    sys.stderr.write("centerlinevote: error: %s\n" % message)
    return code


def main(argv=None):
    args = parser().parse_args(argv)

    # VTK's messages go through observers and become the one-line errors below.
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkSMPTools, vtkStringOutputWindow

    sink = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(sink)
    if args.threads:
        vtkSMPTools.Initialize(args.threads)

    import centerlinevote as cv

    for path in (args.output, args.json, args.maps, args.png):
        if path and not os.path.isdir(os.path.dirname(os.path.abspath(path))):
            return fail(EXIT_USAGE, "the folder of %s does not exist" % path)
    if not args.output.lower().endswith(".vtp"):
        return fail(EXIT_USAGE, "the output must be a .vtp file, not %s" % args.output)

    try:
        surface = cv.read_surface(args.input)
    except cv.InputError as error:
        return fail(EXIT_INPUT, str(error))

    extract = cv.vtkCenterlineExtraction()
    extract.SetInputData(surface)
    extract.SetAccumulationDistance(args.accumulation_distance)
    extract.SetVoxelSize(args.voxel_size)
    extract.SetSamplingDensity(args.sampling_density)
    extract.SetSmoothNormals(not args.no_normal_smoothing)
    extract.SetNormalSmoothingRadius(args.normal_smoothing_radius)
    extract.SetOrientationMode(ORIENTATIONS[args.orientation])
    extract.SetConfidenceThreshold(args.confidence_threshold)
    extract.SetDilationRadius(args.dilation_radius)
    extract.SetGeodesicStep(args.geodesic_step)
    extract.SetMinimumComponentSize(max(1, args.minimum_component_size))
    extract.SetMaximumNumberOfVoxels(max(1, args.max_voxels))
    errors = cv._ErrorLog(extract)
    progress = Progress(not args.quiet)
    extract.AddObserver("ProgressEvent", progress)
    extract.Update()
    progress.close()
    for warning in errors.warnings:
        sys.stderr.write("centerlinevote: warning: %s\n" % warning)
    if errors.messages:
        return fail(EXIT_FAILED, errors.messages[0])

    graph = extract.GetOutput()
    if graph.GetNumberOfPoints() == 0:
        return fail(EXIT_EMPTY, "no centerline found in %s: check the accumulation distance "
                    "(%g, must exceed the widest radius) and the normals"
                    % (args.input, extract.GetEffectiveAccumulationDistance()))

    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataWriter

    write_vtk(vtkXMLPolyDataWriter, graph, args.output)
    if args.maps:
        write_vtk(vtkXMLImageDataWriter, extract.GetConfidenceImage(), args.maps)
    if args.json:
        document = cv.graph_to_dict(graph)
        document["parameters"] = {
            "accumulation_distance": extract.GetEffectiveAccumulationDistance(),
            "voxel_size": extract.GetConfidenceImage().GetSpacing()[0],
            "confidence_threshold": args.confidence_threshold,
            "orientation": args.orientation,
        }
        document["input"] = os.path.abspath(args.input)

        def write_json(temporary):
            with open(temporary, "w") as f:
                json.dump(document, f, indent=1)

        write_atomically(args.json, write_json)
    if args.png:
        from . import preview

        try:
            write_atomically(args.png, lambda temporary: preview.render_png(surface, graph, temporary))
        except RuntimeError as error:
            return fail(EXIT_FAILED, "cannot write the preview: %s" % error)

    if not args.quiet:
        stats = cv.graph_to_dict(graph)
        ends = sum(1 for n in stats["nodes"] if n["degree"] == 1)
        junctions = sum(1 for n in stats["nodes"] if n["degree"] >= 3)
        print("%s: %d vertices, %d branches, %d ends, %d junctions (accumulation distance %g, voxel %g)"
              % (args.output, len(stats["nodes"]), len(stats["branches"]), ends, junctions,
                 extract.GetEffectiveAccumulationDistance(), extract.GetConfidenceImage().GetSpacing()[0]))
    return EXIT_OK
