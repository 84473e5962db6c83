# pvbatch pipelines/paraview/house_view.py RUN [--times T,T,...] [--movie] [--out DIR] [--size W H]
#                                              [--parts PATTERN] [--point-size PX] [--no-bar] [--surface [PVD]]
# A ready view of an sphrun output (issue 24): the fluid particles coloured by speed, the boundary
# parts whose names match PATTERN (default house_*, the house of pipelines/houses) in greys;
# PNGs at the chosen times (DIR/view_t<time>.png) and, with --movie, one PNG per frame
# (DIR/movie/frame_NNNN.png); with --surface the free surface of sphpost isosurface in blue instead
# of the fluid particles. RUN is an sphrun output folder (its frames/series.xdmf, else its
# vtk/series.pvd from sphpost vtk) or one of those files. Headless: xvfb-run -a -s "-screen 0
# 1280x1024x24 -ac" pvbatch ... (ParaView's Python, which cannot be installed beside the build
# dependencies on Debian 12: README, "ParaView, VisIt, h5py").
import argparse
import fnmatch
import os
import sys
import xml.etree.ElementTree as ET


def fail(msg):
    sys.stderr.write("house_view.py: error: %s\n" % msg)
    sys.exit(1)


def parse_args(argv):
    p = argparse.ArgumentParser(prog="house_view.py", description="fluid by speed and house parts, as PNGs")
    p.add_argument("run", help="sphrun output folder, or its frames/series.xdmf or a series.pvd")
    p.add_argument("--times", default="", help="comma-separated times [s] for view_t<time>.png (default: the last)")
    p.add_argument("--movie", action="store_true", help="also one PNG per frame in OUT/movie/")
    p.add_argument("--out", default="", help="output folder (default: RUN/views)")
    p.add_argument("--size", nargs=2, type=int, default=[1280, 720], metavar=("W", "H"), help="image size [px]")
    p.add_argument("--parts", default="house_*", help="boundary parts to show, by name (fnmatch pattern)")
    p.add_argument("--point-size", type=float, default=3.0, help="particle size on screen [px]")
    p.add_argument("--no-bar", action="store_true", help="no colour legend of the speed")
    p.add_argument("--surface", nargs="?", const="auto", default="",
                   help="draw the free surface of sphpost isosurface (RUN/isosurface/series.pvd, or this .pvd) "
                        "instead of the fluid particles")
    return p.parse_args(argv)


def locate(run):
    """The series file of a run and the folder the views go to by default."""
    if os.path.isfile(run):
        if not run.endswith((".xdmf", ".pvd")):
            fail("%s: not a .xdmf or .pvd file" % run)
        return run
    for rel in ("frames/series.xdmf", "vtk/series.pvd"):
        f = os.path.join(run, rel)
        if os.path.isfile(f):
            return f
    fail("%s: no frames/series.xdmf or vtk/series.pvd (is it an sphrun output folder?)" % run)


def tag_names_xdmf(path):
    for info in ET.parse(path).getroot().iter("Information"):
        if info.get("Name") == "tag_names":
            v = info.get("Value", "")
            return v.split(",") if v else []
    return []


def tag_names_vtk(data):
    a = data.GetFieldData().GetAbstractArray("tag_names")
    return [a.GetValue(k) for k in range(a.GetNumberOfValues())] if a else []


def main(argv):
    args = parse_args(argv)
    series = locate(args.run)
    run_dir = args.run if os.path.isdir(args.run) else os.path.dirname(os.path.dirname(os.path.abspath(series)))
    out = args.out or os.path.join(run_dir, "views")
    from paraview import simple as pv
    from paraview import servermanager as sm

    reader = pv.Xdmf3ReaderS(FileName=[series]) if series.endswith(".xdmf") else pv.PVDReader(FileName=series)
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    if isinstance(reader.TimestepValues, float):
        times = [reader.TimestepValues]
    chosen = [float(t) for t in args.times.split(",") if t.strip()] if args.times else [times[-1]]
    for t in chosen:
        if t < times[0] - 1e-9 or t > times[-1] + 1e-9:
            fail("--times %g: outside the run's frames (%g to %g s)" % (t, times[0], times[-1]))
    reader.UpdatePipeline(times[0])
    first = sm.Fetch(reader)
    names = tag_names_xdmf(series) if series.endswith(".xdmf") else tag_names_vtk(first)
    parts = [(k, n) for k, n in enumerate(names) if fnmatch.fnmatch(n, args.parts)]
    if not parts:
        sys.stderr.write("house_view.py: note: no part matches '%s' (parts: %s); showing the fluid only\n"
                         % (args.parts, ", ".join(names) or "none"))

    view = pv.GetActiveViewOrCreate("RenderView")
    view.ViewSize = args.size
    view.OrientationAxesVisibility = 1
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    fluid = pv.Threshold(Input=reader, Scalars=["POINTS", "kind"], LowerThreshold=0, UpperThreshold=0,
                         ThresholdMethod="Between")
    speed = pv.Calculator(Input=fluid, AttributeType="Point Data", ResultArrayName="speed",
                          Function="mag(velocity)")
    lut = pv.GetColorTransferFunction("speed")
    lut.ApplyPreset("Turbo", True)
    if args.surface:
        surf_file = os.path.join(run_dir, "isosurface", "series.pvd") if args.surface == "auto" else args.surface
        if not os.path.isfile(surf_file):
            fail("%s: no free-surface series (make it with: sphpost isosurface %s)" % (surf_file, run_dir))
        surface = pv.PVDReader(FileName=surf_file)
        sd = pv.Show(surface, view)
        sd.SetRepresentationType("Surface")
        sd.ColorArrayName = ["POINTS", ""]
        sd.AmbientColor = sd.DiffuseColor = [0.30, 0.55, 0.90]
    else:
        fd = pv.Show(speed, view)
        fd.SetRepresentationType("Points")
        fd.PointSize = args.point_size
        pv.ColorBy(fd, ("POINTS", "speed"))
        fd.SetScalarBarVisibility(view, not args.no_bar)
    palette = [[0.55, 0.55, 0.55], [0.70, 0.70, 0.70], [0.40, 0.40, 0.40], [0.62, 0.62, 0.62]]  # greys: apart from the speed colours
    for i, (k, name) in enumerate(parts):
        part = pv.Threshold(Input=reader, Scalars=["POINTS", "tag"], LowerThreshold=k, UpperThreshold=k,
                            ThresholdMethod="Between")
        pd = pv.Show(part, view)
        pd.SetRepresentationType("Points")
        pd.PointSize = args.point_size
        pd.ColorArrayName = ["POINTS", ""]  # a solid colour
        pd.AmbientColor = pd.DiffuseColor = palette[i % len(palette)]
        pv.RenameSource(name, part)

    # an oblique view from upstream and above, the whole domain in the frame
    view.ViewTime = times[0]
    pv.Render(view)
    b = first.GetBounds()
    c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    three_d = b[5] - b[4] > 1e-12
    view.CameraFocalPoint = c
    view.CameraPosition = [c[0] - 1.0, c[1] - 2.0, c[2] + 1.2] if three_d else [c[0], c[1], c[2] + 1.0]
    view.CameraViewUp = [0, 0, 1] if three_d else [0, 1, 0]
    view.ResetCamera()

    os.makedirs(out, exist_ok=True)
    written = []

    # one colour scale for every image: 0 to the largest speed of the times written
    shown = chosen + (times if args.movie else [])
    vmax = 1e-6
    for t in shown:
        speed.UpdatePipeline(t)
        a = speed.PointData["speed"]
        if a is not None:
            vmax = max(vmax, a.GetRange()[1])
    lut.RescaleTransferFunction(0.0, vmax)
    lut.AutomaticRescaleRangeMode = "Never"

    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()

    shown_sources = [speed] + [pv.FindSource(n) for _, n in parts]

    def shot(t, path):
        scene.AnimationTime = t
        view.ViewTime = t
        for s in shown_sources:  # every source brought to t before the render, not on demand
            s.UpdatePipeline(t)
        pv.Render(view)
        pv.Render(view)
        pv.SaveScreenshot(path, view, ImageResolution=args.size)
        written.append(path)

    # ParaView 5.11 under Xvfb (Mesa) drew the first screenshot of a session without the fluid
    # (tests/pipelines/png_check.py saw it, also on a fresh CI machine after one warm-up at the
    # same time): warm-up shots at the last and at the first chosen time are thrown away
    warm = os.path.join(out, ".warm-up.png")
    for t in (times[-1], chosen[0]):
        shot(t, warm)
        written.pop()
        os.remove(warm)
    for t in chosen:
        shot(t, os.path.join(out, "view_t%.3f.png" % t))
    if args.movie:
        os.makedirs(os.path.join(out, "movie"), exist_ok=True)
        for n, t in enumerate(times):
            shot(t, os.path.join(out, "movie", "frame_%04d.png" % n))
    print("house_view.py: %d PNGs in %s (%s; %d frames from %g to %g s; speed 0 to %.3g m/s; parts: %s)"
          % (len(written), out, os.path.basename(series), len(times), times[0], times[-1], vmax,
             ", ".join(n for _, n in parts) or "none"))


if __name__ == "__main__":
    main(sys.argv[1:])
