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


def render_png(surface, graph, path, size=(1000, 800)):
    """The surface translucent, the centerline as tubes coloured by radius, to `path`."""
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
        low, high = radius.GetRange() if radius else (0, 1)
        line = vtkPolyDataMapper()
        line.SetInputConnection(tubes.GetOutputPort())
        line.SetScalarModeToUsePointFieldData()
        line.SelectColorArray("Radius")
        line.SetScalarRange(low, high if high > low else low + 1)
        line.ScalarVisibilityOn()
        line_actor = vtkActor()
        line_actor.SetMapper(line)
        renderer.AddActor(line_actor)

        # The vertices as small balls, so that ends and junctions show.
        ball = vtkSphereSource()
        ball.SetRadius(ball_radius)
        glyphs = vtkGlyph3D()
        glyphs.SetInputData(graph)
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
