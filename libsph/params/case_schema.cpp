#include "params/case_schema.hpp"

#include "boundary/repulsive_particles.hpp"

namespace sph {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

// The keys of an open boundary's buffer box ([[outflow]] with a velocity, [[inflow]]): its corners,
// the velocity of the fluid in it, and that velocity's rise from rest at t = 0.
std::vector<ParamDecl> buffer_keys(ParamDecl velocity, const std::string& ramp_help) {
  using enum ParamScope;
  return {vec(Geometry, "min", "m", "lower corner"), vec(Geometry, "max", "m", "upper corner"), std::move(velocity),
          real(Geometry, "ramp", "s", 0.0, 0.0, 1e6, ramp_help)};
}

Schema build() {
  using enum ParamScope;  // every entry names its scope first: Geometry, RunTime or Restart (parameter.hpp)
  Schema s;
  s.title = "sphcoast case file (TOML). Units are SI; vectors have one entry per dimension (x, y[, z]), z up in 3D, y up in 2D.";

  s.sections.push_back({"case", false, "What the case is and its dimension.", {
      name(Geometry, "name", NameUse::Shared, "case", "short name used in logs and output file names"),
      text(Geometry, "description", "", "free text"),
      integer(Geometry, "dim", 2, 2, 3, "number of space dimensions; 2D runs are per unit width (masses in kg/m)"),
  }});

  s.sections.push_back({"resolution", false, "Particle resolution (Section 2.4 of Liang et al. 2010).", {
      real_req(Geometry, "h", "m", 1e-5, 10.0, "smoothing length h; kernel support is 2h"),
      real(Geometry, "h_over_dx", "-", 1.0, 0.5, 3.0, "h divided by the fluid lattice spacing dx (the paper: dx = h)"),
      real(Geometry, "boundary_spacing", "-", RepulsiveParticles<3>::layout().spacing, 0.1, 1.0,
           "spacing of boundary particles as a fraction of dx (the boundary model's layout; the paper: 0.5)"),
      choice(Geometry, "lattice", "square", {"square", "hexagonal"},
             "fluid lattice, one particle per dx^D: square in 2D / simple cubic in 3D (the paper), or hexagonal in "
             "2D / face-centred cubic in 3D, whose rows are closer than dx and which starts at the fluid box's min + r0 "
             "in every axis; the cubic spline's hexagonal lattice is stable under pressure at h = dx in 2D, the fcc "
             "one at h/dx 1.025-1.125 (sphrun notes when the lattice is unstable)"),
      real(Geometry, "jitter", "-", 0.0, 0.0, 0.25,
           "random displacement of every fluid lattice point, uniform in [-jitter, jitter] dx along each axis (a point "
           "it would bring within r0 of a boundary or out of its fluid box stays on the lattice); 0 = none, as in the "
           "paper. 0.1 lets the damping phase leave the cubic spline's lattice, an unstable equilibrium under "
           "pressure, for a stable one (see pipelines/stillwater)"),
      integer(Geometry, "seed", 1, 0, 1e9, "seed of the jitter: the same seed gives the same particles on any machine"),
  }});

  s.sections.push_back({"physics", false, "Fluid model, equations (1)-(6).", {
      real(RunTime, "g", "m/s^2", 9.8, 0.0, 100.0, "gravitational acceleration, acting along -z (3D) or -y (2D)"),
      real_pos(Geometry, "rho0", "kg/m^3", 1000.0, 1e5, "reference density of eq. (4)"),
      real_pos(RunTime, "c", "m/s", 20.0, 1e4, "numerical sound speed C of eq. (4)"),
      real(RunTime, "alpha", "-", 0.001, 0.0, 10.0, "artificial viscosity coefficient of eq. (5)"),
      real(RunTime, "epsilon", "-", 0.5, 0.0, 1.0, "XSPH coefficient of eq. (2)"),
      choice(RunTime, "kernel", "cubic_spline", {"cubic_spline", "wendland_c2"}, "smoothing kernel, support 2h"),
      choice(Geometry, "boundary", "repulsive", {"repulsive", "dummy"},
             "boundary model of walls, parts and bodies: repulsive = the paper's eq. (6), one layer of particles "
             "at boundary_spacing (or analytic planes), the fluid at r0 from them; dummy = layers of particles at dx "
             "to the depth of the kernel support carrying the fluid's pressure (Adami et al. 2012), the fluid at "
             "dx/2 from the wall, every wall as particles"),
      real(Geometry, "D", "m^2/s^2", 0.0, 0.0, 1e6,
           "repulsive-force coefficient of eq. (6); 0 = 5 g H with H the initial fluid height (the tallest "
           "[[fluid]] box, at least dx; Monaghan 1994)"),
      real(Geometry, "r0", "m", 0.0, 0.0, 10.0, "repulsive-force range r0 of eq. (6); 0 = dx (the initial spacing)"),
      real(RunTime, "delta", "-", 0.0, 0.0, 1.0,
           "density diffusion (delta-SPH, Molteni & Colagrossi 2009, with the hydrostatic correction of "
           "Fourtakas et al. 2019) added to eq. (3); 0 = off, as in the paper; 0.1 is the usual value"),
      choice(Geometry, "initial_density", "uniform", {"uniform", "hydrostatic"},
             "initial density: uniform rho0 (the paper) or hydrostatic from each fluid block's top"),
  }});

  s.sections.push_back({"time", false, "Time stepping: leapfrog (kick-drift-kick) or Verlet.", {
      real_req(Restart, "end", "s", 0.0, 1e6, "simulated time after the damping phase"),
      choice(RunTime, "scheme", "leapfrog", {"leapfrog", "verlet"},
             "time integrator: leapfrog = kick-drift-kick, symplectic for (v, rho), two pair passes per step (XSPH and "
             "continuity at x(n), momentum at x(n+1)); verlet = the Verlet scheme of DualSPHysics (v(n+1) = v(n-1) + "
             "2 dt a(n), the same for rho; every verlet_steps-th step from v(n)), all rates from one state in one pair "
             "pass per step, in the main phase (the damping phase runs the leapfrog); its step limit is cfl = 0.37, "
             "the leapfrog's 1.05"),
      integer(RunTime, "verlet_steps", 40, 1, 1000,
              "with scheme = verlet: every verlet_steps-th step advances v and rho from step n instead of n-1, which "
              "damps the scheme's odd-even mode (DualSPHysics's VerletSteps)"),
      real_pos(RunTime, "cfl", "-", 0.25, 2.0, "dt <= cfl * h / (c + max|v|)"),
      real_pos(RunTime, "force_factor", "-", 0.25, 2.0, "dt <= force_factor * sqrt(h / max|a|)"),
      real(RunTime, "dt", "s", 0.0, 0.0, 1.0, "fixed time step; 0 = adaptive from the two conditions above"),
  }});

  s.sections.push_back({"damping", false,
      "Preliminary phase with a large viscosity to reach hydrostatic equilibrium (Section 2.4); "
      "t = 0 is the end of this phase.", {
      boolean(RunTime, "enabled", true, "run the damping phase before t = 0"),
      real(RunTime, "alpha", "-", 0.5, 0.0, 10.0, "artificial viscosity coefficient during the damping phase"),
      real(RunTime, "min_time", "s", 0.2, 0.0, 1e4, "shortest damping phase"),
      real_pos(RunTime, "max_time", "s", 2.0, 1e4, "longest damping phase"),
      real_pos(RunTime, "v_tol", "m/s", 2e-3, 1e3,
               "the phase ends once the RMS fluid speed is below this and the largest fluid acceleration below "
               "a_tol (static equilibrium)"),
      real(RunTime, "a_tol", "m/s^2", 0.1, 0.0, 1e3,
           "largest fluid acceleration (|dv/dt| of eq. 1 with gravity, walls and the normal viscosity) at static "
           "equilibrium, about 1 % of g; the RMS speed alone is also small at the turning point of a slow "
           "oscillation; 0 = RMS speed only"),
      real(RunTime, "relaxation", "1/s", 20.0, 0.0, 1e4,
           "velocity relaxation rate in the damping phase, v *= exp(-rate dt) each step, which damps long "
           "sloshing modes that the viscosity alone takes seconds to remove; 0 = viscosity only"),
  }});

  s.sections.push_back({"output", false,
      "What sphrun writes. Before it starts, sphrun states the size of its output (frames, checkpoints, CSV "
      "series) and refuses to start when the disk cannot hold it.", {
      real_pos(RunTime, "interval", "s", 0.05, 1e6, "simulated time between frames"),
      boolean(RunTime, "damping_frames", false, "also write frames during the damping phase"),
      choice_list(RunTime, "fields", {"x", "v", "rho", "p", "mass", "id", "kind", "tag"},
                  {"x", "v", "rho", "p", "mass", "id", "kind", "tag"},
                  "particle arrays written to each frame: position, velocity, density, pressure, mass, id, kind "
                  "(fluid, boundary, body), boundary-group tag; x, id and kind are always written. sphpost surface "
                  "and wave need rho and mass, vtk and csv write what there is"),
      integer(RunTime, "compression", 4, 0, 9,
              "deflate (gzip) level of the frame and checkpoint datasets, with the shuffle filter; 0 = none"),
  }});

  s.sections.push_back({"checkpoint", false,
      "Checkpoints RUN/checkpoints/checkpoint_STEP.h5 (the whole state, written atomically) from which "
      "`sphrun --restart` resumes; SIGINT and SIGTERM also write one.", {
      integer(Restart, "every_steps", 0, 0, 1e12, "steps between checkpoints; 0 = none by step count"),
      real(Restart, "every_minutes", "min", 30.0, 0.0, 1e6, "wall-clock minutes between checkpoints; 0 = none by time"),
      integer(Restart, "keep", 2, 1, 1000, "checkpoints kept on disk (the newest); older ones are deleted"),
  }});

  s.sections.push_back({"domain", false,
      "Computational box: a fluid particle leaving it stops the run with an error.", {
      vec(Geometry, "min", "m", "lower corner"),
      vec(Geometry, "max", "m", "upper corner"),
      vec(Geometry, "crop_min", "m",
          "lower corner of the crop box: sphgeom drops the fluid and boundary particles outside [crop_min, "
          "crop_max] (analytic walls stay; a rigid body must lie inside, or, fixed, wholly outside, when it is dropped); "
          "empty = no crop",
          false, ""),
      vec(Geometry, "crop_max", "m", "upper corner of the crop box (with crop_min)", false, ""),
      choice(Geometry, "symmetry_axis", "none", {"none", "x", "y"},
             "normal of a mirror-symmetry plane of the scene (a horizontal axis): sphgeom keeps the side "
             "axis <= symmetry_at and the solver gives the particles near the plane mirror-image ghosts "
             "(half the particles for a symmetric scene); force monitors then report a part with its "
             "mirror image; none = no plane"),
      real(Geometry, "symmetry_at", "m", 0.0, -inf, inf, "position of the symmetry plane along symmetry_axis"),
  }});

  s.sections.push_back({"wall", true,
      "A wall: an infinite plane, or a finite planar patch (a segment in 2D, a parallelogram in 3D).", {
      choice(Geometry, "type", "plane", {"plane", "patch"},
             "infinite plane, or a patch spanned by 'edges' from 'point'"),
      choice(Geometry, "representation", "analytic", {"analytic", "particles"},
             "analytic wall equation, or boundary particles at the boundary spacing"),
      vec(Geometry, "point", "m", "a point on the plane; for a patch, its corner"),
      vec(Geometry, "normal", "-", "normal pointing into the fluid (need not be unit length)"),
      vec_list(Geometry, "edges", "m", "patch only: dim-1 edge vectors from 'point' spanning the patch", false),
      name(Geometry, "tag", NameUse::Shared, "wall", "name of the boundary group (for force monitors)"),
      boolean(Geometry, "gate", false,
              "a gate: the wall is removed at t = 0, after the damping phase (analytic walls only)"),
      boolean(Geometry, "solid_behind", false,
              "patch only: the region behind the patch (against its normal, within its outline) is solid "
              "ground, and no fluid is placed there (a ramp, a plain)"),
  }});

  s.sections.push_back({"outflow", true,
      "An outflow region: fluid particles that enter the box are removed and counted (mass ledger in "
      "run.log). With a velocity, a velocity outlet: in the main phase the fluid in the box moves at that "
      "velocity (its acceleration and XSPH correction held at zero) and is removed as it leaves the box's "
      "downstream face, so that the water upstream keeps its depth.",
      buffer_keys(vec(Geometry, "velocity", "m/s",
                      "velocity outlet: the velocity of the fluid in the box, along one axis, out of the box's "
                      "downstream face; the box at least 2h long along it; empty = remove what enters", false, ""),
                  "velocity outlet: the time over which its velocity rises from rest at t = 0 (half a cosine); "
                  "0 = at once")});

  s.sections.push_back({"inflow", true,
      "An inflow: a buffer box, filled with fluid by a [[fluid]] box, whose particles move at 'velocity' in "
      "the main phase (acceleration, XSPH correction and density rate held at zero, the density hydrostatic "
      "below the box's highest particle + dx/2, set at the start and at t = 0) and leave it through its "
      "downstream face into the flow; each time the layer nearest the upstream face has moved a lattice "
      "spacing, a copy of it enters one spacing upstream (counted in run.log's mass ledger; the work the "
      "buffer does goes to the stability guard's energy budget). The depth of the inflow is that of the "
      "fluid in the box.",
      buffer_keys(vec(Geometry, "velocity", "m/s",
                      "the inflow velocity, along one axis (one non-zero component), into the domain through the "
                      "box's downstream face; the box at least 2h long along it (the kernel support of the fluid "
                      "beside it)"),
                  "the time over which the velocity rises from rest at t = 0 (half a cosine; in the damping phase "
                  "the buffer is held at rest along the velocity's axis only, and the water in it settles with the "
                  "rest); 0 = at once")});

  s.sections.push_back({"absorber", true,
      "An absorbing (sponge) zone, e.g. at a flume's far end: in the box the fluid velocity is relaxed toward "
      "zero after each step of the main phase, v *= exp(-rate (s/L)^2 dt), s the distance from the zone's "
      "entrance along 'direction', L the box's length along it.", {
      vec(Geometry, "min", "m", "lower corner"),
      vec(Geometry, "max", "m", "upper corner"),
      choice(Geometry, "direction", "+x", {"+x", "-x", "+y", "-y", "+z", "-z"},
             "the direction the waves travel into the zone: no damping at its entrance, the full rate at the far end"),
      real_pos(Geometry, "rate", "1/s", 10.0, 1e4, "the relaxation rate at the zone's far end"),
  }});

  s.sections.push_back({"monitor", true,
      "A monitor written to RUN/monitors/NAME.csv: the force of eq. (8) on a boundary group "
      "(time_s,Fx_N[,...]), a velocity probe (time_s,vx_m_s,vy_m_s[,vz_m_s]), a water-level gauge "
      "(time_s,eta_m) or a surface pressure gauge (time_s,p_Pa). A point monitor with nothing near writes nan.", {
      name(Geometry, "name", NameUse::Unique, "", "file name of the monitor (RUN/monitors/NAME.csv)", true),
      choice(Geometry, "type", "force", {"force", "probe", "gauge", "pressure", "panel"},
             "force: fluid force on the boundary groups matching 'tag'; probe: fluid velocity at 'point', "
             "kernel-interpolated with Shepard normalisation over the fluid within 2h; gauge: free-surface "
             "height above the horizontal position of 'point' (fluid fraction 0.5, as sphpost surface); pressure: "
             "the pressure at 'point' on a wall, Shepard-interpolated over the dummy wall particles within 2h "
             "(boundary = \"dummy\"), or over the fluid (boundary = \"repulsive\", whose walls carry none); "
             "panel: the force of the pressure on a surface (time_s,Fx_N,...,wet_fraction), -sum p A n over "
             "'samples' points per edge of the panel from 'point' along 'edges', 'normal' toward the fluid"),
      name(Geometry, "tag", NameUse::Pattern, "",
           "force only: boundary group name; a trailing * matches every group starting with the rest "
           "(e.g. \"front_*\")"),
      vec(Geometry, "point", "m", "probe, gauge, pressure and panel (required there): the sampling point (a panel's corner); a "
                        "gauge uses its horizontal coordinates only", false, ""),
      vec_list(Geometry, "edges", "m", "panel only (required there): dim-1 edge vectors from 'point' spanning it", false),
      vec(Geometry, "normal", "-", "panel only (required there): its normal, pointing into the fluid", false, ""),
      integer(Geometry, "samples", 8, 1, 200, "panel only: sample points per edge (samples^(dim-1) in all)"),
      real(Geometry, "interval", "s", 0.0, 0.0, 1e6,
           "time between samples; 0 = every step for a force monitor, the output interval for a probe or "
           "gauge (each sample of those loops over all fluid particles)"),
      real(Geometry, "threshold", "-", 0.5, 0.05, 0.95,
           "gauge only: the kernel fluid fraction that counts as water (0.5 as sphpost surface; lower reads "
           "a thin bore, one particle layer deep, that 0.5 misses)"),
      boolean(Geometry, "wet_time", false,
              "gauge only: add the column first_wet_s, the time of the first sample with water (nan before)"),
  }});

  s.sections.push_back({"body", true,
      "A rigid body (Section 2.3): a box of boundary particles that moves under gravity and the fluid "
      "force of eq. (8) by eq. (7), or by a prescribed motion (a wave maker's paddle); held fixed during the "
      "damping phase.", {
      name(Geometry, "tag", NameUse::Unique, "body", "name of the body and of its boundary group"),
      vec(Geometry, "min", "m", "lower corner of the box"),
      vec(Geometry, "max", "m", "upper corner of the box"),
      real_pos(Geometry, "mass", "kg", 1.0, 1e9, "mass of the body (in 2D: over the width below)"),
      real_pos(Geometry, "width", "m", 1.0, 1e3,
               "2D only: the tank width W the mass is spread over; the 2D body has mass/width per metre"),
      choice(Geometry, "motion", "vertical",
             {"vertical", "translation", "fixed", "sine", "table", "piston_solitary", "piston_regular",
              "flap_regular"},
             "free motion under eq. (7): vertical only (the paper's guide rails), any translation, or none; or "
             "prescribed from the release at t = 0 along 'axis' (the fluid force is logged, its work declared to the "
             "stability guard): sine = amplitude sin(2 pi t / period); table = the offsets of a CSV file; "
             "piston_solitary = Goring's (1978) piston trajectory for a solitary wave of wave_height in depth; "
             "piston_regular = a piston for regular waves of wave_height and period in depth (first-order Biesel "
             "stroke); flap_regular = a flap turning about 'hinge' (on the bed) for the same waves, its face crossing "
             "the still-water level (depth above the hinge) at the flap's first-order Biesel stroke"),
      choice(Geometry, "axis", "x", {"x", "y", "z"},
             "prescribed motions: the axis the body moves along (flap_regular: the horizontal axis its top moves along)"),
      vec(Geometry, "hinge", "m",
          "motion = \"flap_regular\" (required there): the point on the bed the flap turns about, on the paddle along "
          "'axis'; the hinge line is horizontal, normal to 'axis'", false, ""),
      real(Geometry, "amplitude", "m", 0.0, 0.0, 1e3, "motion = \"sine\": the amplitude (required there)"),
      real(Geometry, "period", "s", 0.0, 0.0, 1e4, "motion = \"sine\", \"piston_regular\" and \"flap_regular\": the period (required there)"),
      text(Geometry, "table", "",
           "motion = \"table\": CSV file of rows t, s (time from the release in s, offset along 'axis' in m, "
           "linear between rows, held after the last; times increasing; a header row of names and # comments "
           "allowed; taken relative to the first row); relative to the case file's folder; kept in the case file"),
      real(Geometry, "wave_height", "m", 0.0, 0.0, 1e3,
           "motion = \"piston_solitary\", \"piston_regular\" and \"flap_regular\": the wave height H (crest to "
           "trough; a solitary "
           "wave's crest above still water), required there"),
      real(Geometry, "depth", "m", 0.0, 0.0, 1e4,
           "motion = \"piston_solitary\", \"piston_regular\" and \"flap_regular\": the still-water depth d in "
           "front of the paddle (of the still-water level above the flap's hinge), "
           "required there"),
      real(Geometry, "ramp_periods", "-", 2.0, 0.0, 100.0,
           "motion = \"piston_regular\" and \"flap_regular\": the stroke grows smoothly from 0 over this many "
           "periods"),
      real(Geometry, "floor", "m", 0.0, -1e6, 1e6, "height of the tank bottom under the body"),
      real(Geometry, "stop_gap", "m", 0.0, 0.0, 1e3,
           "the body stops when its bottom comes this close to the floor; 0 = 2h (the paper)"),
      choice(Geometry, "representation", "particles", {"particles", "analytic"},
             "particles: boundary particles on its faces (the paper); analytic: its faces as patches that move "
             "with it, eq. (6) from the distance to them (no particles; boundary = \"repulsive\" only)"),
  }});

  s.sections.push_back({"box", true, "A solid box (a column, a block) made of boundary particles on its surface.", {
      vec(Geometry, "min", "m", "lower corner"),
      vec(Geometry, "max", "m", "upper corner"),
      name(Geometry, "tag", NameUse::Shared, "box", "name of the boundary group (for force monitors)"),
  }});

  s.sections.push_back({"mesh", true,
      "3D only: a solid from a CAD mesh (STL, OBJ, PLY, OFF; e.g. meshes/house_traditional.obj) made of "
      "boundary particles at the boundary spacing; fluid inside it or within r0 of its surface is removed. "
      "Placement: scale, then rotate_z about z through the file origin, or rotate (about x, then y, then z) "
      "about 'centre' (by default the part's own centre), then translate.", {
      text(Geometry, "file", "", "mesh file; a relative path is taken from the case file's directory", true),
      real_pos(Geometry, "scale", "-", 1.0, 1e6, "scale factor applied first (a CAD file in mm: 0.001)"),
      vec(Geometry, "translate", "m", "translation applied last", false, "[0, 0, 0]"),
      real(Geometry, "rotate_z", "deg", 0.0, -360.0, 360.0,
           "rotation about the z axis through the file's origin, after scaling (see rotate for one about the part's "
           "centre)"),
      vec(Geometry, "rotate", "deg", "rotations about the x, then the y, then the z axis, after scaling, about "
                                     "'centre' (e.g. [0, 0, 30]: the part turned in plan where it stands)", false,
          "[0, 0, 0]"),
      vec(Geometry, "centre", "m", "centre of 'rotate', in the file's coordinates after scaling; default: the "
                                   "centre of the part's bounding box", false, ""),
      name(Geometry, "tag", NameUse::Shared, "", "boundary group name for the whole file; empty = one group per named part of the mesh "
                      "(a house gives front_wall, roof, floor, ...)"),
      name(Geometry, "prefix", NameUse::Shared, "",
           "prepended to every boundary group name of this mesh (e.g. \"house_\" gives house_roof, "
           "house_front_wall, ..., so that the monitor tag \"house_*\" is the whole house)"),
      choice(Geometry, "fill", "surface", {"surface", "solid"},
             "boundary particles on the surface only, or also on a lattice filling the inside"),
      boolean(Geometry, "allow_open", false,
              "accept an open (not watertight) surface: surface particles only, no inside test"),
      real(Geometry, "inset", "-", 0.0, 0.0, 1.0,
           "repulsive model: depth of the boundary particles below the surface, as a fraction of dx (a part "
           "thinner than twice it gets one sheet in its middle); 0 = on the surface (the paper); 0.5 = the fluid, "
           "held r0 = dx from them, fills up to the surface with the dx/2 each particle stands for, so an "
           "opening keeps its width instead of losing 2 r0 - dx"),
  }, 3});

  s.sections.push_back({"fluid", true,
      "A box filled with fluid on a lattice of spacing dx anchored at 'min'; particles within r0 of "
      "any boundary, or inside a solid, are removed.", {
      vec(Geometry, "min", "m", "lower corner"),
      vec(Geometry, "max", "m", "upper corner"),
      vec(Geometry, "velocity", "m/s", "initial velocity", false, ""),
      choice(Geometry, "wave", "none", {"none", "solitary", "from_frame"},
             "solitary: the box is the still water (depth d = its height) and starts as a solitary wave travelling "
             "along +x: filled up to the surface of eq. (9), d + wave_height sech^2(k (x - crest)), with the "
             "first-order velocity u = c eta / (d + eta), w = -z du/dx (c of eq. 10, z above the box's bottom); "
             "from_frame: the box's lattice is water where the 2D run's frame 'frame' holds fluid (fluid fraction >= "
             "1/2) and takes its interpolated velocity and density; in 3D the frame's (x, z) plane is extruded "
             "across y (a laterally uniform flow computed in 2D, nested into a 3D scene; the fill reaches above the "
             "box's top to the frame's surface); run either without the damping phase (damping.enabled = false), "
             "which would take the wave's velocity away"),
      real(Geometry, "wave_height", "m", 0.0, 0.0, 1e3, "wave = \"solitary\": the crest's height H above still water"),
      real(Geometry, "crest", "m", 0.0, -1e6, 1e6, "wave = \"solitary\": the crest's x at t = 0"),
      text(Geometry, "frame", "",
           "wave = \"from_frame\": a frame file (RUN/frames/frame_NNNNNN.h5) of a 2D run with the same fluid "
           "(rest density, C) and boundary model, and the fields x, v, rho, mass; relative to the case file's "
           "folder. With repulsive walls the frame is sampled (dx - its dx) / 2 lower, so that the water's depth "
           "above a bed is the frame's. This run's t = 0 is the frame's time (sphgeom prints it)"),
  }});
  return s;
}
}  // namespace

const Schema& case_schema() {
  static const Schema s = build();
  return s;
}

}  // namespace sph
