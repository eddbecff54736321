// Every class of bad input is refused before any work, with file, line and key named on one line.
#include "io/case_file.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <regex>
#include <string>

#include "core/error.hpp"
#include "io/geometry.hpp"

namespace wavesph {
namespace {

const std::string kGood = R"([resolution]
dx = 0.01

[[geometry.wall]]
name = "tank"
points = [[0.0, 0.5], [0.0, 0.0], [0.5, 0.0], [0.5, 0.5]]

[[geometry.fluid]]
shape = "below_level"
level = 0.3

[time]
end = 1.0
)";

// Replaces the first occurrence of `from` in `base` (default: the good case).
std::string edit(const std::string& from, const std::string& to, const std::string& base = kGood) {
  std::string s = base;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
  return s;
}

// Parses (and builds the geometry of) `text`; returns the error message, or "" if accepted.
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    const Case c = parse_case(text, "bad.toml", sets);
    build_scene(c);
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
    return m;
  }
  return "";
}

// The message names the file and line, the key, and the reason.
void expect_refused(const std::string& msg, const std::string& key, const std::string& reason, int line = -1) {
  ASSERT_FALSE(msg.empty()) << "accepted, expected an error about " << key;
  EXPECT_NE(msg.find(key), std::string::npos) << msg;
  EXPECT_NE(msg.find(reason), std::string::npos) << msg;
  if (line > 0) {
    EXPECT_NE(msg.find("bad.toml:" + std::to_string(line) + ":"), std::string::npos) << msg;
  }
}

TEST(CaseFile, GoodCaseIsAcceptedWithDefaultsFilledIn) {
  const Case c = parse_case(kGood, "good.toml");
  EXPECT_EQ(c.name, "good");
  EXPECT_DOUBLE_EQ(c.sph.dx, 0.01);
  EXPECT_NEAR(c.sph.h, 0.92 * std::sqrt(2.0) * 0.01, 1e-15);
  EXPECT_EQ(c.sph.kernel, "quadratic");
  EXPECT_EQ(c.sph.viscosity, "laminar_sps");
  EXPECT_EQ(c.sph.integrator, Integrator::kPredictorCorrector);
  EXPECT_EQ(parse_case(kGood, "good.toml", {"numerics.integrator=\"verlet\""}).sph.integrator, Integrator::kVerlet);
  EXPECT_DOUBLE_EQ(c.sph.cfl, 0.2);
  EXPECT_EQ(c.sph.shepard.period, 30);
  EXPECT_EQ(c.sph.density_diffusion, 0.0);  // off unless named
  // The resolved case holds every default and parses back to the same case.
  const std::string resolved = resolved_toml(c);
  for (const char* key :
       {"cfl", "kernel", "h_coefficient", "snapshot_interval", "series_interval", "headroom", "density_diffusion"}) {
    EXPECT_NE(resolved.find(key), std::string::npos) << key;
  }
  const Case again = parse_case(resolved, "resolved.toml");
  EXPECT_EQ(resolved_toml(again).substr(resolved_toml(again).find('\n')), resolved.substr(resolved.find('\n')));
}

TEST(CaseFile, UnknownKeyIsRefused) {
  expect_refused(error_of(edit("dx = 0.01", "dx = 0.01\ndz = 0.01")), "resolution.dz", "unknown key", 3);
  expect_refused(error_of("colour = 1\n" + kGood), "colour", "unknown key", 1);
  expect_refused(error_of(edit("[time]", "[times]\nx=1\n[time]")), "times", "unknown key");
  expect_refused(error_of(edit("level = 0.3", "level = 0.3\nlevle = 0.2")), "geometry.fluid[0].levle", "unknown key");
}

TEST(CaseFile, MissingKeyIsRefused) {
  expect_refused(error_of(edit("dx = 0.01", "")), "resolution.dx", "missing", 1);
  expect_refused(error_of(edit("end = 1.0", "")), "time.end", "missing");
  expect_refused(error_of(edit("level = 0.3", "")), "geometry.fluid[0].level", "missing");
}

TEST(CaseFile, WrongTypeIsRefused) {
  expect_refused(error_of(edit("dx = 0.01", "dx = \"fine\"")), "resolution.dx", "must be a number", 2);
  expect_refused(error_of(edit("end = 1.0", "end = true")), "time.end", "must be a number");
  expect_refused(error_of(edit("[[geometry.wall]]", "[numerics]\nxsph = 1\n[[geometry.wall]]")), "numerics.xsph",
                 "true or false");
  expect_refused(error_of(edit("[[0.0, 0.5], [0.0, 0.0]", "[[0.0, 0.5], [0.0]")), "geometry.wall[0].points",
                 "must be [x, z]");
}

TEST(CaseFile, OutOfRangeAndUnphysicalValuesAreRefused) {
  expect_refused(error_of(edit("dx = 0.01", "dx = -0.01")), "resolution.dx", "must be > 0", 2);
  expect_refused(error_of(edit("dx = 0.01", "dx = 0")), "resolution.dx", "must be > 0");
  // 1.5e11 particles, more than a 32-bit id numbers: refused before any is made.
  expect_refused(error_of(edit("dx = 0.01", "dx = 1e-6")), "resolution.dx", "more than the 4294967295", 2);
  expect_refused(error_of(edit("[[geometry.wall]]", "[numerics]\ncfl = 1.5\n[[geometry.wall]]")), "numerics.cfl",
                 "must be in (0, 1]");
  expect_refused(error_of(edit("end = 1.0", "end = -2")), "time.end", "must be > 0");
  expect_refused(error_of(edit("[[geometry.wall]]", "[numerics]\ndensity_diffusion = 1.5\n[[geometry.wall]]")),
                 "numerics.density_diffusion", "must be in [0, 1]", 5);
  expect_refused(error_of(kGood, {"numerics.density_diffusion=-0.1"}), "numerics.density_diffusion",
                 "must be in [0, 1]");
  expect_refused(error_of(kGood, {"numerics.density_diffusion=\"strong\""}), "numerics.density_diffusion",
                 "must be a number");
  EXPECT_DOUBLE_EQ(parse_case(kGood, "good.toml", {"numerics.density_diffusion=0.1"}).sph.density_diffusion, 0.1);
  expect_refused(error_of(kGood, {"numerics.density_diffusion_form=marrone"}), "numerics.density_diffusion_form",
                 "unknown value");
  EXPECT_TRUE(
      parse_case(kGood, "good.toml", {"numerics.density_diffusion_form=antuono"}).sph.density_diffusion_renormalised);
  expect_refused(error_of(edit("[[geometry.wall]]", "[numerics]\nkernel = \"gaussian\"\n[[geometry.wall]]")),
                 "numerics.kernel", "unknown value \"gaussian\"");
  expect_refused(error_of(edit("[time]", "[output]\nseries_interval = 0\n[time]")), "output.series_interval",
                 "must be > 0");
  expect_refused(error_of(edit("[time]", "[fluid]\ndensity = -1\n[time]")), "fluid.density", "must be > 0");
  expect_refused(error_of(edit("[time]", "[checkpoint]\ninterval = -1\n[time]")), "checkpoint.interval", "must be ≥ 0");
  expect_refused(error_of(edit("[time]", "[checkpoint]\nwall_interval = -1\n[time]")), "checkpoint.wall_interval",
                 "must be ≥ 0");
  expect_refused(error_of(edit("[time]", "[checkpoint]\nkeep = 0\n[time]")), "checkpoint.keep", "must be in [1, 1000]");
  expect_refused(error_of(edit("[time]", "[checkpoint]\nevery = 1\n[time]")), "checkpoint.every", "unknown key");
}

TEST(CaseFile, PolylineThatDoesNotCloseIsRefused) {
  const std::string block = edit("name = \"tank\"", "name = \"tank\"\nclosed = true");
  expect_refused(error_of(block), "geometry.wall[0].points", "does not close");
  const std::string open_polygon =
      edit("shape = \"below_level\"\nlevel = 0.3",
           "shape = \"polygon\"\npoints = [[0.1, 0.1], [0.2, 0.1], [0.2, 0.2], [0.1, 0.25]]");
  expect_refused(error_of(open_polygon), "geometry.fluid[0].points", "does not close");
  expect_refused(error_of(edit("[0.5, 0.0], [0.5, 0.5]", "[0.5, 0.0], [0.5, 0.0]")), "geometry.wall[0].points",
                 "zero-length");
}

TEST(CaseFile, FluidOutsideTheWallsIsRefused) {
  const std::string outside =
      edit("shape = \"below_level\"\nlevel = 0.3", "shape = \"rectangle\"\nmin = [0.4, 0.0]\nmax = [0.7, 0.2]");
  expect_refused(error_of(outside), "geometry.fluid[0]", "outside the walls", 8);
  expect_refused(error_of(edit("level = 0.3", "level = 0.8")), "geometry.fluid[0].level", "above the top of the walls");
  // A region that starts beyond the walls' end is empty (fuzzing found it: its lattice's first column,
  // 1.4e61 m / dx, overflowed the index).
  expect_refused(error_of(edit("level = 0.3", "level = 0.3\nx_min = 1.4e61")), "geometry.fluid[0]", "is empty", 8);
  // A rectangle inside the box but on the solid side of a sloping wall.
  const std::string slope = R"([resolution]
dx = 0.01
[[geometry.wall]]
points = [[0.0, 0.5], [0.0, 0.0], [0.5, 0.0], [1.0, 0.5]]
[[geometry.fluid]]
shape = "rectangle"
min = [0.6, 0.0]
max = [0.9, 0.05]
[time]
end = 1.0
)";
  expect_refused(error_of(slope), "geometry.fluid[0]", "solid side");
}

TEST(CaseFile, OverridesFromTheCommandLine) {
  const Case c =
      parse_case(kGood, "good.toml",
                 {"resolution.dx=0.02", "numerics.kernel=wendland_c2", "numerics.filter.type=none", "time.end=0.5"});
  EXPECT_DOUBLE_EQ(c.sph.dx, 0.02);
  EXPECT_EQ(c.sph.kernel, "wendland_c2");
  EXPECT_EQ(c.sph.shepard.period, 0);
  EXPECT_DOUBLE_EQ(c.t_end, 0.5);
  // The same validation, naming the override.
  const std::string m = error_of(kGood, {"resolution.dx=-1"});
  expect_refused(m, "resolution.dx", "must be > 0");
  EXPECT_NE(m.find("--set resolution.dx=-1"), std::string::npos) << m;
  expect_refused(error_of(kGood, {"numerics.cfl=2"}), "numerics.cfl", "must be in (0, 1]");
  expect_refused(error_of(kGood, {"numerics.speed=2"}), "numerics.speed", "unknown key");
  expect_refused(error_of(kGood, {"numerics.kernel=gauss"}), "numerics.kernel", "unknown value");
  expect_refused(error_of(kGood, {"cfl"}), "--set cfl", "section.key=value");
  // The kernel correction restricted to a region needs the correction.
  const Case kgc =
      parse_case(kGood, "good.toml",
                 {"numerics.kernel_gradient_correction=true", "numerics.kernel_gradient_correction_x_min=0.2"});
  EXPECT_DOUBLE_EQ(kgc.sph.kernel_correction_x_min, 0.2);
  expect_refused(error_of(kGood, {"numerics.kernel_gradient_correction_x_min=0.2"}),
                 "numerics.kernel_gradient_correction_x_min", "needs kernel_gradient_correction = true");
  // An entry of an array of tables, counted from 0 as the errors name it.
  const Case moved =
      parse_case(kGood, "good.toml", {"geometry.wall[0].points=[[0.0, 0.6], [0.0, 0.0], [0.7, 0.0], [0.7, 0.6]]"});
  EXPECT_DOUBLE_EQ(moved.walls[0].points[2][0], 0.7);
  expect_refused(error_of(kGood, {"geometry.wall[3].name=x"}), "geometry.wall[3]", "names no table");
  expect_refused(error_of(kGood, {"geometry.fluid[99999999999999999999].x_min=1"}),
                 "geometry.fluid[99999999999999999999]", "names no table");  // beyond size_t
  expect_refused(error_of(kGood, {"geometry.wall[0].colour=1"}), "geometry.wall[0].colour", "unknown key");
}

// A flume: the tank reaches 0.3 m behind a paddle at x = 0.
const std::string kFlume = R"([resolution]
dx = 0.02

[[geometry.wall]]
name = "tank"
points = [[-0.3, 0.6], [-0.3, 0.0], [3.0, 0.0], [3.0, 0.6]]

[[geometry.wall]]
name = "paddle"
points = [[0.0, 0.6], [0.0, 0.0]]

[[geometry.fluid]]
shape = "below_level"
level = 0.3
x_min = 0.0

[wavemaker]
wall = "paddle"
height = 0.05
period = 1.5

[[gauge]]
name = "G1"
x = 1.0

[time]
end = 1.0
)";

std::string flume_edit(const std::string& from, const std::string& to) { return edit(from, to, kFlume); }

TEST(CaseFile, WavemakerAndGauges) {
  const Case c = parse_case(kFlume, "flume.toml");
  ASSERT_TRUE(c.wavemaker);
  EXPECT_DOUBLE_EQ(c.wavemaker->ramp, 3.0);         // default 2 T
  EXPECT_DOUBLE_EQ(c.wavemaker->drift_time, 15.0);  // default 10 T
  EXPECT_TRUE(c.wavemaker->absorption);
  EXPECT_EQ(c.wavemaker->order, 1);
  EXPECT_EQ(build_scene(parse_case(kFlume, "flume.toml", {"wavemaker.order=2"})).piston->order, 2);
  // "auto": second order where the bound harmonic is below half the first (this wave, kd = 0.77: 0.15 of
  // it), first order for the long wave of kd = 0.27 whose bound harmonic is 0.8 of the first.
  EXPECT_EQ(parse_case(kFlume, "flume.toml", {"wavemaker.order=\"auto\""}).wavemaker->order, 2);
  EXPECT_EQ(parse_case(flume_edit("period = 1.5", "period = 4.0\norder = \"auto\""), "flume.toml").wavemaker->order, 1);
  ASSERT_EQ(c.gauges.size(), 1u);
  EXPECT_EQ(c.gauges[0].name, "G1");
  const Scene sc = build_scene(c);
  ASSERT_TRUE(sc.piston);
  EXPECT_NEAR(sc.piston->wave.depth, 0.3, 1e-12);
  std::size_t n_paddle = 0;
  for (Kind k : sc.particles.kind) n_paddle += k == Kind::kPiston;
  EXPECT_EQ(n_paddle, 31u);  // 0.6 m at Δb = 0.02 m
  EXPECT_NE(resolved_toml(c).find("drift_time"), std::string::npos) << "defaults in the resolved case";

  // Each bad edit of the flume: {from, to, key named, reason}.
  const std::array<std::array<const char*, 4>, 17> bad = {{
      {"wall = \"paddle\"", "wall = \"flap\"", "wavemaker.wall", "no geometry.wall"},
      {"[[0.0, 0.6], [0.0, 0.0]]", "[[0.0, 0.0], [0.0, 0.6]]", "wavemaker.wall", "from top to bottom"},
      {"height = 0.05", "height = -0.05", "wavemaker.height", "must be > 0"},
      {"height = 0.05", "", "wavemaker.height", "missing"},
      {"period = 1.5", "period = 1.5\ndrift_time = 1.0", "wavemaker.drift_time", "must be ≥ period"},
      {"period = 1.5", "period = 1.5\nabsorb = true", "wavemaker.absorb", "unknown key"},
      {"[-0.3, 0.6], [-0.3, 0.0]", "[-0.01, 0.6], [-0.01, 0.0]", "wavemaker", "behind the paddle"},
      {"x = 1.0", "x = 4.0", "gauge[0].x", "outside the walls"},
      {"name = \"G1\"", "name = \"G,1\"", "gauge[0].name", "without commas"},
      {"[time]", "[[gauge]]\nname = \"G1\"\nx = 2.0\n[time]", "gauge[1].name", "already the name"},
      // The wave must be resolved by the particles and must not break at the paddle (L = 2.45 m, kd = 0.77).
      {"period = 1.5", "period = 1e-6", "wavemaker.period", "particles per wavelength"},
      {"period = 1.5", "period = 0.3", "wavemaker.period", "L ≥ 0.2 m"},
      {"height = 0.05", "height = 0.24", "wavemaker.height", "breaking limit"},
      {"height = 0.05", "height = 0.02", "wavemaker.height", "not more than dx"},
      {"period = 1.5", "period = 1.5\norder = 3", "wavemaker.order", "must be 1"},
      {"period = 1.5", "period = 1.5\norder = \"second\"", "wavemaker.order", "or \"auto\""},
      // A long wave in shallow water (kd = 0.27): its bound harmonic is 0.8 of the first.
      {"period = 1.5", "period = 4.0\norder = 2", "wavemaker.order", "below half the first"},
  }};
  for (const auto& [from, to, key, reason] : bad) expect_refused(error_of(flume_edit(from, to)), key, reason);
  expect_refused(error_of(kFlume, {"wavemaker.absorption=maybe"}), "wavemaker.absorption", "must be");
}

// Pressure probes: a point (x, z) within the walls' box, on a wall too; names default to P1, P2, … and
// must differ.
TEST(CaseFile, PressureProbes) {
  const Case c = parse_case(kFlume, "flume.toml", {"pressure_probe=[{name=\"face\", x=3.0, z=0.1}, {x=1.0, z=0.2}]"});
  ASSERT_EQ(c.pressure_probes.size(), 2u);
  EXPECT_EQ(c.pressure_probes[0].name, "face");
  EXPECT_DOUBLE_EQ(c.pressure_probes[0].x, 3.0);  // on the tank's end wall
  EXPECT_EQ(c.pressure_probes[1].name, "P2");
  EXPECT_DOUBLE_EQ(c.pressure_probes[1].z, 0.2);
  EXPECT_NE(resolved_toml(c).find("P2"), std::string::npos) << "the default name in the resolved case";
  EXPECT_TRUE(parse_case(kFlume, "flume.toml").pressure_probes.empty());
  // {--set, key named, reason}
  const std::array<std::array<const char*, 3>, 5> bad = {{
      {"pressure_probe=[{x=3.1, z=0.1}]", "pressure_probe[0].x", "outside the walls"},
      {"pressure_probe=[{x=1.0, z=-0.1}]", "pressure_probe[0].z", "outside the walls"},
      {"pressure_probe=[{x=1.0}]", "pressure_probe[0].z", "missing"},
      {"pressure_probe=[{x=1.0, z=0.1, name=\"a\"}, {x=2.0, z=0.1, name=\"a\"}]", "pressure_probe[1].name",
       "already the name"},
      {"pressure_probe=[{x=1.0, z=0.1, y=0.0}]", "pressure_probe[0].y", "unknown key"},
  }};
  for (const auto& [set, key, reason] : bad) expect_refused(error_of(kFlume, {set}), key, reason);
}

// The walls' depth factor ε(z) (DESIGN.md §2): 0.02 above the still water, 0.02 + D/d below it, 1 next to
// the bed; per wall, `depth_factor = "none"` gives it the full repulsion over its whole height and
// `"pressure"` lets ε follow the fluid's pressure where that is larger (wall_eps_p = 1), `"pressure_only"`
// lets the pressure alone set it (wall_eps_z = 0.02, wall_eps_p = 1).
TEST(CaseFile, WallDepthFactorIsChosenPerWall) {
  struct Eps {
    double z, eps_z, eps_p;
  };
  auto eps_of = [](const Scene& sc, Kind kind) {
    std::vector<Eps> out;  // the wall particles of `kind`
    for (std::size_t i = 0; i < sc.particles.size(); ++i) {
      if (sc.particles.kind[i] == kind) {
        out.push_back({sc.particles.z[i], sc.particles.wall_eps_z[i], sc.particles.wall_eps_p[i]});
      }
    }
    return out;
  };
  auto still_water = [](double z) {
    const double D = 0.3 - z;
    return D < 0 ? 0.02 : D / 0.3 > 0.98 ? 1.0 : 0.02 + D / 0.3;
  };
  const auto with = eps_of(build_scene(parse_case(kFlume, "flume.toml")), Kind::kPiston);
  ASSERT_EQ(with.size(), 31u);
  for (const Eps& e : with) {
    EXPECT_DOUBLE_EQ(e.eps_z, still_water(e.z)) << "z = " << e.z;
    EXPECT_EQ(e.eps_p, 0.0);
  }
  const Scene off = build_scene(parse_case(kFlume, "flume.toml", {"geometry.wall[1].depth_factor=\"none\""}));
  for (const Eps& e : eps_of(off, Kind::kPiston)) EXPECT_EQ(e.eps_z, 1.0) << "z = " << e.z;
  const Scene pressure = build_scene(parse_case(kFlume, "flume.toml", {"geometry.wall[1].depth_factor=\"pressure\""}));
  for (const Eps& e : eps_of(pressure, Kind::kPiston)) {
    EXPECT_DOUBLE_EQ(e.eps_z, still_water(e.z)) << "z = " << e.z;
    EXPECT_EQ(e.eps_p, 1.0);
  }
  const Scene only = build_scene(parse_case(kFlume, "flume.toml", {"geometry.wall[1].depth_factor=\"pressure_only\""}));
  for (const Eps& e : eps_of(only, Kind::kPiston)) {
    EXPECT_EQ(e.eps_z, 0.02) << "z = " << e.z;
    EXPECT_EQ(e.eps_p, 1.0);
  }
  // The other walls keep theirs.
  for (const Scene* sc : {&off, &pressure, &only}) {
    double tank_min = 1.0, tank_p = 0.0;
    for (const Eps& e : eps_of(*sc, Kind::kWall)) {
      tank_min = std::min(tank_min, e.eps_z);
      tank_p = std::max(tank_p, e.eps_p);
    }
    EXPECT_DOUBLE_EQ(tank_min, 0.02);
    EXPECT_EQ(tank_p, 0.0);
  }
  expect_refused(error_of(kFlume, {"geometry.wall[1].depth_factor=\"deep\""}), "geometry.wall[1].depth_factor",
                 "expected one of");
}

// In earlier versions depth_factor was a boolean (true, the default: the still-water factor; false: ε(z) = 1),
// and runs made then carry it in their case.toml, which `analyze` and `check` read: it still reads, as
// the choice it meant, and the resolved case then holds the choice.
TEST(CaseFile, WallDepthFactorOfEarlierVersionsStillReads) {
  for (const auto& [flag, meant] : {std::pair{"true", "still_water"}, std::pair{"false", "none"}}) {
    const Case old = parse_case(kFlume, "flume.toml", {std::string("geometry.wall[1].depth_factor=") + flag});
    const Case now = parse_case(kFlume, "flume.toml", {std::string("geometry.wall[1].depth_factor=\"") + meant + "\""});
    EXPECT_EQ(old.walls[1].depth_factor, now.walls[1].depth_factor) << flag;
    EXPECT_NE(resolved_toml(old).find(std::string("depth_factor = '") + meant + "'"), std::string::npos) << flag;
  }
}

TEST(CaseFile, SyntaxErrorNamesTheLine) {
  const std::string m = error_of(edit("dx = 0.01", "dx = = 0.01"));
  ASSERT_FALSE(m.empty());
  EXPECT_NE(m.find("bad.toml:2:"), std::string::npos) << m;
}

const std::string kBreakwater = R"([resolution]
dx = 0.01

[[geometry.wall]]
name = "flume"
points = [[3.0, 0.8], [3.0, 0.0], [3.62, 0.0]]

[[geometry.fluid]]
shape = "below_level"
level = 0.326

[breakwater]
berm_width = 0.20

[time]
end = 1.0
)";

TEST(CaseFile, BreakwaterDrawsItsWallsAndTheCaissonFace) {
  const Case c = parse_case(kBreakwater, "bw.toml");
  ASSERT_TRUE(c.breakwater);
  const BreakwaterSpec& b = *c.breakwater;
  EXPECT_DOUBLE_EQ(b.face_x, 4.34);  // DESIGN.md §4 defaults
  EXPECT_DOUBLE_EQ(b.crest_z, 0.566);
  EXPECT_NEAR(b.cot_slope(), 0.52 / 0.181, 1e-12);
  EXPECT_DOUBLE_EQ(b.l_int, 0.08);  // defaults in spacings: 8 dx, dy = d_int = 2 dx
  EXPECT_DOUBLE_EQ(b.dy, 0.02);
  EXPECT_DOUBLE_EQ(b.d_int, 0.02);
  ASSERT_EQ(c.walls.size(), 3u);
  EXPECT_EQ(c.walls[1].name, "mound");
  EXPECT_EQ(c.walls[2].name, "caisson");
  const Scene sc = build_scene(c);
  ASSERT_TRUE(sc.caisson && sc.section);
  EXPECT_DOUBLE_EQ(sc.grid.x_sink, 4.64);  // the back edge of a 0.30 m caisson
  EXPECT_NEAR(sc.section->d, 0.145, 1e-12);
  EXPECT_NEAR(sc.section->h_c, 0.24, 1e-12);
  // The caisson's particles are tagged; no fluid in the mound, in the caisson or behind it.
  std::size_t n_caisson = 0;
  for (std::size_t i = 0; i < sc.particles.size(); ++i) {
    const Particles& s = sc.particles;
    if (s.kind[i] == Kind::kCaisson) ++n_caisson;
    if (s.kind[i] != Kind::kFluid) continue;
    EXPECT_LT(s.x[i], 4.34) << "fluid at or behind the face";
    if (s.x[i] > 3.62) {
      EXPECT_GT(s.z[i], std::min(0.181, (s.x[i] - 3.62) / b.cot_slope())) << "fluid in the mound";
    }
  }
  EXPECT_EQ(n_caisson, 39u + 30u);  // face 0.385 m and crest 0.30 m at Δb = 0.01 m (the last point once)

  const std::array<std::array<const char*, 4>, 7> bad = {{
      {"berm_width = 0.20", "berm_width = 0.80", "breakwater.caisson_face_x", "would not rise"},
      {"berm_width = 0.20", "berm_width = 0.2\ncaisson_crest_z = 0.1", "breakwater.caisson_crest_z", "above the berm"},
      {"berm_width = 0.20", "berm_width = 0.2\ncaisson_width = 0.01", "breakwater.caisson_width", "must be ≥ 2h"},
      {"berm_width = 0.20", "berm_width = 0.2\n[breakwater.force]\nl_int = 0.005", "breakwater.force.l_int",
       "must be > dx"},
      {"berm_width = 0.20", "berm_width = 0.2\nequivalent_berm = \"toe\"", "breakwater.equivalent_berm",
       "unknown value"},
      {"level = 0.326", "level = 0.15", "breakwater.mound_height", "above the berm"},
      // Still water over the crest: refused by the reader, so that check, formulas and run agree.
      {"level = 0.326", "level = 0.6", "breakwater.caisson_crest_z", "below the still-water level"},
  }};
  for (const auto& [from, to, key, reason] : bad) expect_refused(error_of(edit(from, to, kBreakwater)), key, reason);
}

TEST(CaseFile, BaseFileIsMergedUnderTheCase) {
  const std::string dir = std::string(WAVESPH_SOURCE_DIR) + "/cases/breakwater/";
  const Case c8 = load_case(dir + "case08.toml");
  const Case c1 = load_case(dir + "case01.toml");
  // The case's own keys, the base's for the rest; the resolved case has no `base` left.
  EXPECT_DOUBLE_EQ(c8.wavemaker->height, 0.12);
  EXPECT_DOUBLE_EQ(c8.wavemaker->period, 1.3);
  EXPECT_EQ(c8.name, "case08");
  EXPECT_DOUBLE_EQ(c8.fluids.at(0).level, 0.326);
  EXPECT_DOUBLE_EQ(c1.fluids.at(0).level, 0.186);
  EXPECT_EQ(c8.gauges.size(), 3u);
  EXPECT_EQ(resolved_toml(c8).find("base ="), std::string::npos);
  // The 14 cases differ from case 8 only in d and H (and their names).
  for (int n = 1; n <= 14; ++n) {
    const Case c = load_case(dir + fmt::format("case{:02}.toml", n));
    Case same = load_case(dir + "case08.toml", {fmt::format("geometry.fluid[0].level={}", c.fluids.at(0).level),
                                                fmt::format("wavemaker.height={}", c.wavemaker->height),
                                                fmt::format("case.name=\"{}\"", c.name),
                                                fmt::format("case.description=\"{}\"", c.description)});
    EXPECT_EQ(resolved_toml(c).substr(resolved_toml(c).find('\n')),
              resolved_toml(same).substr(resolved_toml(same).find('\n')))
        << "case " << n;
  }
  // An error in the base names the base file; a missing base is refused.
  expect_refused(error_of("base = \"nowhere.toml\"\n"), "base", "does not exist");
}

// numerics.preset gives the defaults of the keys it names; a key the case sets wins; "reference" is the
// reference scheme, the same resolved case as no preset.
TEST(CaseFile, NumericsPresetGivesDefaultsThatTheCaseOverrides) {
  const std::string dir = std::string(WAVESPH_SOURCE_DIR) + "/cases/breakwater/";
  const Case ref = load_case(dir + "case08.toml");
  EXPECT_EQ(ref.preset, "reference");
  EXPECT_EQ(ref.sph.kernel, "quadratic");
  EXPECT_DOUBLE_EQ(ref.h_coefficient, 0.92);
  EXPECT_EQ(ref.sph.density_diffusion, 0.0);
  EXPECT_EQ(ref.sph.shepard.period, 30);
  for (const WallSpec& w : ref.walls) EXPECT_EQ(w.type, 0) << w.name;  // repulsive
  const Case named = load_case(dir + "case08.toml", {"numerics.preset=\"reference\""});
  EXPECT_EQ(resolved_toml(named).substr(resolved_toml(named).find('\n')),
            resolved_toml(ref).substr(resolved_toml(ref).find('\n')));

  const Case waves = load_case(dir + "case08_waves.toml");
  EXPECT_EQ(waves.preset, "waves");
  EXPECT_EQ(waves.sph.kernel, "wendland_c2");
  EXPECT_DOUBLE_EQ(waves.h_coefficient, 1.2);
  EXPECT_DOUBLE_EQ(waves.sph.h, 1.2 * std::sqrt(2.0) * waves.sph.dx);
  EXPECT_DOUBLE_EQ(waves.sph.density_diffusion, 0.1);
  EXPECT_EQ(waves.sph.shepard.period, 0);                                // no Shepard filter
  ASSERT_EQ(waves.walls.size(), 4u);                                     // flume, paddle, mound, caisson
  for (const WallSpec& w : waves.walls) EXPECT_EQ(w.type, 1) << w.name;  // dummy_free_slip
  EXPECT_EQ(ref.wavemaker->order, 1);                                    // the reference study's first-order paddle
  EXPECT_EQ(waves.wavemaker->order, 2);  // Madsen's second-order motion (notes/flume_decay.md §29)
  // Everything else is case 8's.
  EXPECT_DOUBLE_EQ(waves.wavemaker->height, ref.wavemaker->height);
  EXPECT_EQ(waves.sph.kernel_correction, ref.sph.kernel_correction);

  // The case's own keys win over the preset's.
  const Case mixed =
      load_case(dir + "case08_waves.toml", {"numerics.kernel=\"quadratic\"", "geometry.wall[1].type=\"repulsive\"",
                                            "breakwater.wall_type=\"dummy_no_slip\"", "resolution.h_coefficient=1.0"});
  EXPECT_EQ(mixed.sph.kernel, "quadratic");
  EXPECT_DOUBLE_EQ(mixed.h_coefficient, 1.0);
  EXPECT_EQ(mixed.walls[0].type, 1);
  EXPECT_EQ(mixed.walls[1].type, 0);
  EXPECT_EQ(mixed.walls[2].type, 2);
  EXPECT_DOUBLE_EQ(mixed.sph.density_diffusion, 0.1);
  expect_refused(error_of(kGood, {"numerics.preset=\"fast\""}), "numerics.preset", "expected one of");
}

TEST(CaseFile, ShippedCasesAreValid) {
  for (const char* name : {"still_tank", "dam_break", "flume", "flume_empty", "breakwater/still_water",
                           "breakwater/case08", "breakwater/case08_waves"}) {
    const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/" + name + ".toml");
    const Scene s = build_scene(c);
    EXPECT_GT(s.n_fluid, 1000u) << name;
    EXPECT_GT(s.n_wall, 100u) << name;
  }
}

}  // namespace
}  // namespace wavesph
