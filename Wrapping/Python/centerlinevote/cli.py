# SPDX-License-Identifier: BSD-3-Clause
"""The centerlinevote command: the centerline graph of a tubular surface scan."""
import argparse
import json
import math
import os
import sys
import tempfile

from . import parameters as _parameters
from .parameters import snake_case

EXIT_OK = 0
EXIT_USAGE = 2  # argparse's own
EXIT_INPUT = 3  # the input file cannot be used
EXIT_FAILED = 4  # the method refused the input or the parameters
EXIT_EMPTY = 5  # it ran, but found no centerline
EXIT_WRITE = 6  # an output could not be written (no file was changed)
EXIT_NO_VTK = 7  # this Python cannot import VTK
EXIT_INTERRUPTED = 130  # SIGINT or SIGTERM (no file was changed)

#: The outputs: option, its attribute, the extension of what is written there.
OUTPUTS = (
    ("-o", "output", ".vtp"),
    ("--json", "json", ".json"),
    ("--maps", "maps", ".vti"),
    ("--png", "png", ".png"),
    ("--table", "table", ".csv"),
)

EPILOG = """\
lengths are in the units of the input file; defaults are the filters' own. Output:
a VTK PolyData (.vtp) whose points are the graph vertices (point data Radius,
Confidence, Degree) and whose lines are its branches (cell data BranchId, Length);
with --geometry each branch has points of its own and the measures (Abscissas,
Curvature, Torsion, frames; Tortuosity, MeanRadius per branch; junction angles in
field data), with --sections also the cross-sections of the input surface.

exit codes: 0 done, 2 bad arguments or an output that cannot be written (found
before any work), 3 input file missing or unreadable, 4 the input or the
parameters were refused (the message says why), 5 no centerline found (no file
written), 6 an output could not be written, 7 this Python has no VTK, 130
interrupted (Ctrl-C or SIGTERM). On any error no existing file is changed.
"""

#: Short and earlier names of some parameters' options; the others are --kebab-case of the name.
FLAGS = {
    "AccumulationDistance": ("-R", "--accumulation-distance"),
    "ConfidenceThreshold": ("-t", "--confidence-threshold"),
    "GeodesicStep": ("-g", "--geodesic-step"),
    "OrientationMode": ("--orientation", "--orientation-mode"),
    "SmoothNormals": ("--no-normal-smoothing", "--no-smooth-normals"),
    "MaximumNumberOfVoxels": ("--max-voxels", "--maximum-number-of-voxels"),
    "ComputeGeometry": ("--geometry", "--compute-geometry"),
    "NumberOfOctaves": ("--octaves", "--number-of-octaves"),
    "ComputeSections": ("--sections", "--compute-sections"),
    "ImageLabel": ("--label", "--image-label"),
    "ImageIsoValue": ("--iso-value", "--image-iso-value"),
}


def in_range(kind, minimum, maximum):
    """An argparse type: a number of `kind` within [minimum, maximum] (None: unbounded)."""
    cast = float if kind == "double" else int

    def check(text):
        try:
            value = cast(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                "not a%s number: %s" % ("n integer" if cast is int else "", text)
            )
        if (minimum is not None and not value >= minimum) or (
            maximum is not None and not value <= maximum
        ):
            bounds = "[%s, %s]" % (minimum, maximum) if maximum is not None else ">= %s" % minimum
            raise argparse.ArgumentTypeError(
                "must be %s, not %s" % ("in " + bounds if maximum is not None else bounds, text)
            )
        return value

    return check


def help_text(p, default):
    """Parameter p's first sentence, and its default once: the sentence of its
    documentation that says what the default is ("0 (default) is 3 voxels.": an
    automatic value is not a length of 0), else `default` in brackets."""
    sentences = [s if s.endswith(".") else s + "." for s in p.documentation.split(". ")]
    said = [s for s in sentences[1:] if "default" in s.lower()]
    if "default" in p.summary.lower():
        text = p.summary
    else:
        text = "%s %s" % (p.summary, said[0]) if said else "%s (%s)" % (p.summary, default)
    return text.replace("%", "%%")  # argparse formats help with %


def add_parameter(group, p):
    """The option of parameter p: its range and choices from its property file, its default from C++."""
    flags = FLAGS.get(p.name, ("--" + snake_case(p.name).replace("_", "-"),))
    default = p.default()
    if p.boolean:
        # Only an option that turns the default off.
        group.add_argument(
            *flags,
            dest=p.name,
            action="store_const",
            const=not default,
            default=None,
            help=help_text(p, "default: %s" % ("on" if default else "off")),
        )
    elif p.choices:
        names = {v: k for k, v in p.choices.items()}
        group.add_argument(
            *flags,
            dest=p.name,
            choices=sorted(p.choices),
            default=None,
            help=help_text(p, "default %s" % names[default]),
        )
    else:
        group.add_argument(
            *flags,
            dest=p.name,
            type=in_range(p.kind, p.minimum, p.maximum),
            default=None,
            metavar="X" if p.kind == "double" else "N",
            help=help_text(p, "default %g" % default),
        )


def thread_count(text):
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError("must be at least 1, not %s" % text)
    return value


def parser():
    p = argparse.ArgumentParser(
        prog="centerlinevote",
        description="Extract the centerline graph of a tubular shape (pipe, hose, branch, "
        "vessel) from a surface mesh or a point cloud (with or without normals), including partial, noisy, "
        "open scans, by confidence vote in a normal accumulation map.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "input",
        metavar="INPUT",
        help="mesh or point cloud: OFF, PLY, STL, OBJ, VTP or VTK; point lists XYZ, TXT, CSV, PTS; "
        "LAS, LAZ (with the Python package laspy)",
    )
    p.add_argument(
        "-o",
        "--output",
        metavar="OUTPUT.vtp",
        required=True,
        help="the centerline graph (VTK XML PolyData)",
    )
    titles = {
        "ImageSurface": "an image input (.vti, .mha, .mhd, .nii, .nii.gz, .nrrd): its surface",
        "Accumulation": "step 1, accumulation",
        "Confidence": "step 2, vote",
        "Graph": "step 3, graph",
        "Geometry": "measures on the centerline (with --geometry, --sections or --table)",
        # The composite's own, by their group in ParaView's panel:
        "Scales": "scales: octaves of ray length",
        "Measures on the centerline": "measures: what to compute",
    }
    for stage, _ in _parameters.STAGES + (_parameters.COMPOSITE,):
        groups = {}
        for parameter in _parameters.parameters(stage):
            title = titles[parameter.group if stage == _parameters.COMPOSITE[0] else stage]
            if title not in groups:
                groups[title] = p.add_argument_group("%s (lengths in input units)" % title)
            add_parameter(groups[title], parameter)
    o = p.add_argument_group("more outputs")
    o.add_argument(
        "--json",
        metavar="FILE",
        help="the graph as JSON: nodes, edges, branches, radii, parameters",
    )
    o.add_argument(
        "--maps", metavar="FILE.vti", help="the accumulation, confidence and radius images"
    )
    o.add_argument(
        "--png",
        metavar="FILE",
        help="a preview: the surface, and the centerline as tubes coloured by radius",
    )
    o.add_argument(
        "--table",
        metavar="FILE.csv",
        help="one row per branch (length, chord, tortuosity, curvature, radius; with "
        "--sections the mean section area): implies --geometry",
    )
    p.add_argument(
        "--threads", type=thread_count, metavar="N", help="threads to use (default: all cores)"
    )
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar and no summary")
    p.add_argument("--version", action="store_true", help="print the version and stop")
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


class Outputs:
    """The output files, checked before any work and written all or none.

    Each is first a temporary file beside its destination (made at check time, which
    proves the folder writable), moved to its name only once all are written.
    """

    def __init__(self):
        self.temporary = {}  # destination -> temporary

    def check(self, args):
        """A usage error (a sentence) for an output the run could not write, or None."""
        given = os.path.realpath(args.input)
        seen = {}
        for flag, attribute, extension in OUTPUTS:
            path = getattr(args, attribute)
            if not path:
                continue
            real = os.path.realpath(path)
            if real == given:
                return "%s %s is the input: choose another name, it would be replaced" % (
                    flag,
                    path,
                )
            if real in seen:
                return "%s and %s name the same file, %s" % (seen[real], flag, path)
            seen[real] = flag
            if not path.lower().endswith(extension):
                return "%s writes a %s file, not %s" % (flag, extension, path)
            folder = os.path.dirname(os.path.abspath(path))
            if not os.path.isdir(folder):
                return "the folder of %s does not exist" % path
            if os.path.isdir(path):
                return "%s %s is a folder" % (flag, path)
            try:
                handle, temporary = tempfile.mkstemp(
                    prefix=".centerlinevote-", suffix=extension, dir=folder
                )
            except OSError as error:
                return "cannot write %s: %s" % (path, error.strerror or error)
            os.close(handle)
            self.temporary[path] = temporary
        return None

    def write(self, path, write):
        """Call write(temporary) for the output `path`."""
        write(self.temporary[path])

    def commit(self):
        """Move every written output to its name."""
        umask = os.umask(0)
        os.umask(umask)
        for path, temporary in self.temporary.items():
            # mkstemp makes the file private; give it the permissions of a normal file.
            os.chmod(temporary, 0o666 & ~umask)
            os.replace(temporary, path)
        self.temporary = {}

    def discard(self):
        for temporary in self.temporary.values():
            if os.path.exists(temporary):
                os.remove(temporary)
        self.temporary = {}


def vtk_writer(writer_class, data, path):
    def write(temporary):
        writer = writer_class()
        writer.SetFileName(temporary)
        writer.SetInputData(data)
        writer.SetDataModeToAppended()
        writer.SetCompressorTypeToZLib()
        if writer.Write() != 1:
            raise OSError("cannot write %s" % path)

    return write


def fail(code, message):
    sys.stderr.write("centerlinevote: error: %s\n" % message)
    return code


def configure(extract, args):
    """Set the parameters given on the command line; the others keep the filters' defaults."""
    for p in _parameters.parameters():
        value = getattr(args, p.name)
        if value is not None:
            getattr(extract, "Set" + p.name)(p.choices[value] if p.choices else value)
    if getattr(args, "table", None):
        extract.SetComputeGeometry(True)


def used_parameters(extract):
    """Every parameter of the run, by its snake-case name, and the ray length and voxel used."""
    used = {
        snake_case(p.name): getattr(extract, "Get" + p.name)() for p in _parameters.parameters()
    }
    used["accumulation_distance"] = extract.GetEffectiveAccumulationDistance()
    used["voxel_size"] = extract.GetConfidenceImage().GetSpacing()[0]
    used["octave_accumulation_distances"] = octave_lengths(extract)
    return used


def octave_lengths(extract):
    """The ray lengths of the octaves that found something (the first one's alone: one scale)."""
    lengths = extract.GetCenterlineGraph().GetFieldData().GetArray("OctaveAccumulationDistances")
    if lengths is None:
        return [extract.GetEffectiveAccumulationDistance()]
    return [lengths.GetValue(k) for k in range(lengths.GetNumberOfTuples())]


def maps_from_blocks(image, guard, path):
    """The maps of a grid held in blocks (field data) as point data, every few voxels
    along each axis so that they fit the voxel guard, as vtkExtractAccumulationMaps
    gives them."""
    from . import vtkExtractAccumulationMaps

    dims = image.GetDimensions()
    rate = 1
    while math.prod((d - 1) // rate + 1 for d in dims) > guard:
        rate += 1
    extract = vtkExtractAccumulationMaps()
    extract.SetInputData(image)
    extract.SetSampleRate(rate, rate, rate)
    extract.SetMaximumNumberOfVoxels(guard)
    extract.Update()
    if rate > 1:
        sys.stderr.write(
            "centerlinevote: note: the maps are held in blocks (the grid, %d x %d x %d, is over "
            "--max-voxels %d): %s has them every %d voxels along each axis\n"
            % (*dims, guard, path, rate)
        )
    return extract.GetOutput()


def write_outputs(args, outputs, surface, extract):
    """The graph and the other outputs asked for, into their temporary files."""
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataWriter

    from .export import branch_table, graph_to_dict, measures_to_dict

    centerline = extract.GetOutput()  # the graph, or measured with --geometry / --sections
    graph = extract.GetCenterlineGraph()
    measured = extract.GetComputeGeometry() or extract.GetComputeSections()
    outputs.write(args.output, vtk_writer(vtkXMLPolyDataWriter, centerline, args.output))
    if args.maps:
        image = extract.GetConfidenceImage()
        if image.GetNumberOfPoints() and image.GetPointData().GetNumberOfArrays() == 0:
            image = maps_from_blocks(image, extract.GetMaximumNumberOfVoxels(), args.maps)
        outputs.write(args.maps, vtk_writer(vtkXMLImageDataWriter, image, args.maps))
    if args.json:
        document = graph_to_dict(graph)
        if measured:
            document["measures"] = measures_to_dict(centerline)
        document["parameters"] = used_parameters(extract)
        document["input"] = os.path.abspath(args.input)

        def write_json(temporary):
            with open(temporary, "w") as f:
                json.dump(document, f, indent=1)

        outputs.write(args.json, write_json)
    if args.table:

        def write_table(temporary):
            with open(temporary, "w", newline="") as f:
                branch_table(centerline, f)

        outputs.write(args.table, write_table)
    if args.png:
        from . import preview

        try:
            outputs.write(args.png, lambda temporary: preview.render_png(surface, graph, temporary))
        except RuntimeError as error:
            raise OSError("cannot write the preview: %s" % error)


def summary(args, extract):
    from .export import graph_to_dict

    stats = graph_to_dict(extract.GetCenterlineGraph())
    ends = sum(1 for n in stats["nodes"] if n["degree"] == 1)
    junctions = sum(1 for n in stats["nodes"] if n["degree"] >= 3)
    octaves = octave_lengths(extract)
    return (
        "%s: %d vertices, %d branches, %d ends, %d junctions (accumulation distance %g, voxel %g%s)"
        % (
            args.output,
            len(stats["nodes"]),
            len(stats["branches"]),
            ends,
            junctions,
            extract.GetEffectiveAccumulationDistance(),
            extract.GetConfidenceImage().GetSpacing()[0],
            "; octaves at ray lengths %s" % ", ".join("%g" % l for l in octaves)
            if len(octaves) > 1
            else "",
        )
    )


def vtk_missing():
    """A sentence when this Python cannot import VTK (and so this package), else None."""
    try:
        import vtkmodules.vtkCommonCore  # noqa: F401

        from . import CenterlineVoteFilters  # noqa: F401
    except ImportError as error:
        return (
            "this Python (%s) cannot import VTK (%s): run centerlinevote with the Python that "
            "has VTK (Debian: /usr/bin/python3 with python3-vtk9), or make its virtual "
            "environment from it with --system-site-packages" % (sys.executable, error)
        )
    return None


class Interrupt:
    """SIGINT and SIGTERM ask the running filter to stop (it stops at its next check)."""

    def __init__(self):
        import signal

        self.received = None
        self.algorithm = None
        self.previous = {s: signal.signal(s, self.handle) for s in (signal.SIGINT, signal.SIGTERM)}

    def handle(self, number, frame):
        self.received = number
        if self.algorithm is not None:
            self.algorithm.SetAbortExecute(1)

    def restore(self):
        import signal

        for number, handler in self.previous.items():
            signal.signal(number, handler)


def main(argv=None):
    from . import __version__

    if argv is None:
        argv = sys.argv[1:]
    if "--version" in argv:
        print("centerlinevote %s" % __version__)
        return EXIT_OK
    missing = vtk_missing()
    if missing:
        return fail(EXIT_NO_VTK, missing)
    args = parser().parse_args(argv)

    # VTK's messages go through observers and become the one-line errors below.
    from vtkmodules.vtkCommonCore import (
        vtkLogger,
        vtkOutputWindow,
        vtkSMPTools,
        vtkStringOutputWindow,
    )

    vtkOutputWindow.SetInstance(vtkStringOutputWindow())
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)  # readers also log there directly
    if args.threads:
        vtkSMPTools.Initialize(args.threads)

    from .CenterlineVoteFilters import vtkCenterlineExtraction
    from .errors import ErrorLog
    from .reading import InputError, read_surface

    interrupt = Interrupt()
    outputs = Outputs()
    try:
        problem = outputs.check(args)
        if problem:
            return fail(EXIT_USAGE, problem)
        try:
            surface = read_surface(args.input)
        except InputError as error:
            return fail(EXIT_INPUT, str(error))

        extract = vtkCenterlineExtraction()
        extract.SetInputData(surface)
        configure(extract, args)
        errors = ErrorLog(extract)
        progress = Progress(not args.quiet)
        extract.AddObserver("ProgressEvent", progress)
        interrupt.algorithm = extract
        if interrupt.received is None:
            extract.Update()
        interrupt.algorithm = None
        progress.close()
        if interrupt.received is not None:
            return fail(EXIT_INTERRUPTED, "interrupted: no file was written")
        for warning in errors.warnings:
            sys.stderr.write("centerlinevote: warning: %s\n" % warning)
        if errors.messages:
            return fail(EXIT_FAILED, errors.messages[0])
        if extract.GetCenterlineGraph().GetNumberOfPoints() == 0:
            return fail(
                EXIT_EMPTY,
                "no centerline found in %s: check the accumulation distance "
                "(%g, must exceed the widest radius) and the normals"
                % (args.input, extract.GetEffectiveAccumulationDistance()),
            )
        try:
            if surface.IsA("vtkImageData"):  # the surface found in it
                surface = extract.GetImageSurfaceFilter().GetOutput()
            write_outputs(args, outputs, surface, extract)
            if interrupt.received is not None:
                return fail(EXIT_INTERRUPTED, "interrupted: no file was written")
            outputs.commit()
        except OSError as error:
            return fail(EXIT_WRITE, "%s; no file was changed" % (error.strerror or error))
    finally:
        outputs.discard()
        interrupt.restore()
    if not args.quiet:
        print(summary(args, extract))
        print(
            "look at it: paraview %s (Tube filter, coloured by Radius)%s"
            % (args.output, ", or open %s" % args.png if args.png else "")
        )
    return EXIT_OK
