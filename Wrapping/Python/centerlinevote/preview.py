# SPDX-License-Identifier: BSD-3-Clause
"""A PNG preview of a centerline inside its surface, rendered off screen."""
import os
import shutil
import subprocess
import time


class _VirtualDisplay:
    """Start Xvfb when there is no display (VTK's X render window needs one)."""

    def __init__(self):
        self.process = None

    def __enter__(self):
        if os.environ.get("DISPLAY"):
            return self
        xvfb = shutil.which("Xvfb")
        if not xvfb:
            raise RuntimeError("no display: run under xvfb-run, or install Xvfb")
        for number in range(99, 140):
            if os.path.exists("/tmp/.X11-unix/X%d" % number) or os.path.exists(
                "/tmp/.X%d-lock" % number
            ):
                continue
            self.process = subprocess.Popen(
                [xvfb, ":%d" % number, "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
            for _ in range(100):
                if os.path.exists("/tmp/.X11-unix/X%d" % number):
                    os.environ["DISPLAY"] = ":%d" % number
                    return self
                time.sleep(0.05)
            self.process.kill()
        raise RuntimeError("could not start Xvfb")

    def __exit__(self, *exc):
        if self.process is not None:
            self.process.terminate()
            self.process.wait()
            del os.environ["DISPLAY"]


def _vertex_spacing(graph):
    """The median distance between consecutive vertices of the branches (infinite: none)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    lines = graph.GetLines()
    if graph.GetNumberOfPoints() == 0 or lines is None or lines.GetNumberOfCells() == 0:
        return float("inf")
    points = vtk_to_numpy(graph.GetPoints().GetData())
    offsets = vtk_to_numpy(lines.GetOffsetsArray())
    chains = vtk_to_numpy(lines.GetConnectivityArray())
    inner = np.ones(len(chains) - 1, bool)
    inner[offsets[1:-1] - 1] = False  # no step from one branch's last vertex to the next's first
    steps = np.linalg.norm(points[chains[1:]] - points[chains[:-1]], axis=1)[inner]
    return float(np.median(steps)) if len(steps) else float("inf")


def _ends_and_junctions(graph):
    """The vertices of `graph` whose degree is not 2 (ends, junctions, lone ones), as points."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData

    out = vtkPolyData()
    points = vtkPoints()
    n = graph.GetNumberOfPoints()
    if n > 0:
        degree = np.zeros(n, dtype=int)
        lines = graph.GetLines()
        if lines is not None and lines.GetNumberOfCells() > 0:
            offsets = vtk_to_numpy(lines.GetOffsetsArray())
            chains = vtk_to_numpy(lines.GetConnectivityArray())
            inner = np.ones(len(chains) - 1, bool)
            inner[offsets[1:-1] - 1] = False  # no step from one branch to the next
            steps = np.stack([chains[:-1], chains[1:]], axis=1)[inner]
            np.add.at(degree, steps.ravel(), 1)
        where = vtk_to_numpy(graph.GetPoints().GetData())[degree != 2]
        points.SetData(numpy_to_vtk(np.ascontiguousarray(where, dtype=float), deep=True))
    out.SetPoints(points)
    return out


def colour_range(values):
    """The range the colours span: from the 1st to the 99th percentile of `values`
    (the whole range under 100 of them), never empty; (0, 1) without any. A few
    outliers, a neuron's cell body among its neurites, do not squeeze the rest into
    one colour; values beyond take the end colours."""
    import numpy as np

    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    if len(values) == 0:
        return 0.0, 1.0
    if len(values) < 100:
        low, high = float(values.min()), float(values.max())
    else:
        low, high = (float(v) for v in np.percentile(values, [1, 99]))
    return low, high if high > low else low + 1.0


def render_png(surface, graph, path, size=(1000, 800)):
    """The surface translucent, the centerline as tubes coloured by radius, to `path`."""
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkFiltersCore import vtkTubeFilter
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkFiltersCore import vtkGlyph3D
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
    from vtkmodules.vtkRenderingCore import (
        vtkActor,
        vtkPolyDataMapper,
        vtkRenderer,
        vtkRenderWindow,
        vtkWindowToImageFilter,
    )
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)
    import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text of the scalar bar)

    with _VirtualDisplay():
        diagonal = surface.GetLength() or 1.0
        # Tubes and balls a fraction of the picture, but never wider than the
        # vertices are apart (a neuron: thousands of vertices over a wide extent).
        spacing = _vertex_spacing(graph)
        tube_radius = min(diagonal / 250, spacing / 4)
        ball_radius = min(diagonal / 160, spacing / 2.5)
        renderer = vtkRenderer()
        renderer.SetBackground(1, 1, 1)
        mesh = vtkPolyDataMapper()
        mesh.SetInputData(surface)
        mesh.ScalarVisibilityOff()
        mesh_actor = vtkActor()
        mesh_actor.SetMapper(mesh)
        mesh_actor.GetProperty().SetColor(0.75, 0.78, 0.82)
        mesh_actor.GetProperty().SetOpacity(0.3)
        mesh_actor.GetProperty().BackfaceCullingOff()
        renderer.AddActor(mesh_actor)

        tubes = vtkTubeFilter()
        tubes.SetInputData(graph)
        tubes.SetRadius(tube_radius)
        tubes.SetNumberOfSides(16)
        tubes.CappingOn()
        radius = graph.GetPointData().GetArray("Radius")
        low, high = colour_range(numpy_support.vtk_to_numpy(radius) if radius else [])
        line = vtkPolyDataMapper()
        line.SetInputConnection(tubes.GetOutputPort())
        line.SetScalarModeToUsePointFieldData()
        line.SelectColorArray("Radius")
        line.SetScalarRange(low, high)
        line.ScalarVisibilityOn()
        line_actor = vtkActor()
        line_actor.SetMapper(line)
        renderer.AddActor(line_actor)
        # The lines too, a few pixels wide: over a wide extent (a neuron) the tubes,
        # no wider than the vertices are apart, are thinner than a pixel.
        thin = vtkPolyDataMapper()
        thin.SetInputData(graph)
        thin.SetScalarModeToUsePointFieldData()
        thin.SelectColorArray("Radius")
        thin.SetScalarRange(low, high)
        thin.SetLookupTable(line.GetLookupTable())
        thin.ScalarVisibilityOn()
        thin_actor = vtkActor()
        thin_actor.SetMapper(thin)
        thin_actor.GetProperty().SetLineWidth(3)
        renderer.AddActor(thin_actor)

        # Ends and junctions as small balls (every vertex as one hid the colours of
        # a graph of thousands, a neuron's).
        ball = vtkSphereSource()
        ball.SetRadius(ball_radius)
        glyphs = vtkGlyph3D()
        glyphs.SetInputData(_ends_and_junctions(graph))
        glyphs.SetSourceConnection(ball.GetOutputPort())
        glyphs.ScalingOff()
        balls = vtkPolyDataMapper()
        balls.SetInputConnection(glyphs.GetOutputPort())
        balls.ScalarVisibilityOff()
        balls_actor = vtkActor()
        balls_actor.SetMapper(balls)
        balls_actor.GetProperty().SetColor(0.1, 0.1, 0.1)
        renderer.AddActor(balls_actor)

        # The scalar bar has a strip of its own, so it never hides the shape.
        renderer.SetViewport(0.0, 0.0, 0.85, 1.0)
        legend = vtkRenderer()
        legend.SetViewport(0.85, 0.0, 1.0, 1.0)
        legend.SetBackground(1, 1, 1)
        bar = vtkScalarBarActor()
        bar.SetLookupTable(line.GetLookupTable())
        bar.SetTitle("Radius")
        bar.SetNumberOfLabels(4)
        bar.GetTitleTextProperty().SetColor(0, 0, 0)
        bar.GetLabelTextProperty().SetColor(0, 0, 0)
        bar.SetMaximumWidthInPixels(90)
        bar.SetPosition(0.1, 0.1)
        bar.SetWidth(0.8)
        bar.SetHeight(0.8)
        legend.AddActor2D(bar)

        camera = renderer.GetActiveCamera()
        camera.SetPosition(0.4, -1.0, 1.2)
        camera.SetFocalPoint(0, 0, 0)
        camera.SetViewUp(0, 0, 1)
        renderer.ResetCamera()

        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetSize(*size)
        window.AddRenderer(renderer)
        window.AddRenderer(legend)
        window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.ReadFrontBufferOff()
        grab.Update()
        writer = vtkPNGWriter()
        writer.SetFileName(path)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
        window.Finalize()
        if not os.path.exists(path) or os.path.getsize(path) == 0:
            raise RuntimeError("the PNG writer wrote nothing")
