#include "run/probes.hpp"

#include <optional>
#include <string>

#include <fmt/format.h>

#include "io/hdf5_snapshot.hpp"
#include "physics/caisson_force.hpp"
#include "physics/eos.hpp"
#include "physics/piston.hpp"

namespace fs = std::filesystem;

namespace wavesph {
namespace {

// A probe of one file: its columns, then one row per output time.
class SeriesProbe : public Probe {
 public:
  SeriesProbe(const fs::path& file, const std::vector<std::string>& columns, bool resume)
      : series_(file.string(), columns, resume) {}
  std::vector<CsvSeries*> files() override { return {&series_}; }

 protected:
  CsvSeries series_;
};

// series/diagnostics.csv: the step, the particle counts, mass, energies, density range, the particles
// lost and the overtopping (physics/diagnostics.hpp).
class DiagnosticsProbe final : public SeriesProbe {
 public:
  DiagnosticsProbe(const fs::path& dir, bool resume)
      : SeriesProbe(dir / "diagnostics.csv",
                    {"t", "step", "dt", "n_fluid", "n_wall", "mass", "e_kin", "e_pot", "rho_min", "rho_max", "n_lost",
                     "x_max", "z_max", "v_max", "n_overtopped", "overtopping"},
                    resume) {}
  void sample(const ProbeInput& in) override {
    const Clock& k = in.clock;
    const Diagnostics& d = in.diagnostics;
    series_.row({k.t, static_cast<double>(k.step), k.dt, static_cast<double>(d.n_fluid), static_cast<double>(d.n_wall),
                 d.mass, d.e_kin, d.e_pot, d.rho_min, d.rho_max, static_cast<double>(k.n_lost), d.x_max, d.z_max,
                 d.v_max, static_cast<double>(k.n_overtopped), k.overtopped_volume});
  }
};

template <class Spec>
std::vector<std::string> time_and_names(const std::vector<Spec>& specs) {
  std::vector<std::string> cols{"t"};
  for (const Spec& s : specs) cols.push_back(s.name);
  return cols;
}

// series/gauges.csv: η = z_s − d at each free-surface gauge [m] (physics/free_surface.hpp).
class GaugeProbe final : public SeriesProbe {
 public:
  GaugeProbe(const fs::path& dir, const Case& c, double z_swl, bool resume)
      : SeriesProbe(dir / "gauges.csv", time_and_names(c.gauges), resume), gauges_(c.gauges), z_swl_(z_swl) {}
  void sample(const ProbeInput& in) override {
    row_.assign(1, in.clock.t);
    for (const GaugeSpec& g : gauges_) row_.push_back(in.stepper.surface_level(g.x) - z_swl_);
    series_.row(row_);
  }

 private:
  std::vector<GaugeSpec> gauges_;
  double z_swl_;
  std::vector<double> row_;
};

// series/pressure_probes.csv: the pressure at each probe's point [Pa] (physics/point_pressure.hpp).
class PressureProbe final : public SeriesProbe {
 public:
  PressureProbe(const fs::path& dir, const Case& c, bool resume)
      : SeriesProbe(dir / "pressure_probes.csv", time_and_names(c.pressure_probes), resume),
        probes_(c.pressure_probes) {}
  void sample(const ProbeInput& in) override {
    row_.assign(1, in.clock.t);
    for (const PressureProbeSpec& p : probes_) row_.push_back(in.stepper.pressure_at(p.x, p.z));
    series_.row(row_);
  }

 private:
  std::vector<PressureProbeSpec> probes_;
  std::vector<double> row_;
};

// series/paddle.csv: the wavemaker's position and velocity at the end of the step, its absorption
// velocity, and η measured in front of it at the start of the step beside the target η.
class PaddleProbe final : public SeriesProbe {
 public:
  PaddleProbe(const fs::path& dir, bool resume)
      : SeriesProbe(dir / "paddle.csv",
                    {"t", "position", "velocity", "absorption_velocity", "eta_paddle", "eta_target"}, resume) {}
  void sample(const ProbeInput& in) override {
    const Piston& p = *in.stepper.piston();
    const PistonState& st = p.state();
    const double t = in.clock.t;
    series_.row({t, p.position(t), p.velocity(t), st.u_c, st.eta_measured, p.target_eta(st.t)});
  }
};

// series/caisson_force.csv (the control-volume force and the caisson's wall reaction [N/m]) and
// series/caisson_pressure.csv (the pressure of each element of the caisson's face [Pa]), from one
// evaluation of the control-volume integrator (physics/caisson_force.hpp); and the particles at the largest
// force so far in snapshots/max_force.h5, for the report's picture of the largest impact.
class CaissonProbe final : public Probe {
 public:
  CaissonProbe(const fs::path& dir, const Scene& scene, bool resume)
      : integrator_(*scene.caisson, TaitEos(scene.sph.rho0, scene.sph.c0)),
        force_((dir / "series" / "caisson_force.csv").string(), {"t", "force_cv", "force_wall"}, resume),
        pressure_((dir / "series" / "caisson_pressure.csv").string(), pressure_columns(), resume),
        snapshots_(dir / "snapshots") {}
  void sample(const ProbeInput& in) override {
    const Particles& s = in.stepper.particles();
    const double t = in.clock.t;
    const double f_cv = integrator_.evaluate(s, elements_);
    force_.row({t, f_cv, in.clock.step > 0 ? caisson_wall_reaction(s) : 0.0});  // no forces before the first step
    if (f_cv > max_force_) {
      max_force_ = f_cv;
      const fs::path file = snapshots_ / "max_force.h5", tmp = snapshots_ / "max_force.h5.tmp";
      write_snapshot(tmp.string(), s, t, in.clock.step);
      fs::rename(tmp, file);  // never a half-written picture
    }
    row_.assign(1, t);
    row_.insert(row_.end(), elements_.begin(), elements_.end());
    pressure_.row(row_);
  }
  std::vector<CsvSeries*> files() override { return {&force_, &pressure_}; }
  void visit_state(StateVisitor& v) override { v.value("output/max_force", max_force_); }

 private:
  std::vector<std::string> pressure_columns() const {
    std::vector<std::string> cols{"t"};
    for (double z : integrator_.element_z()) cols.push_back(fmt::format("p@{:.5f}", z));
    return cols;
  }
  ControlVolumeIntegrator integrator_;
  CsvSeries force_, pressure_;
  fs::path snapshots_;
  double max_force_ = 0;                // largest force_cv so far [N/m]
  std::vector<double> elements_, row_;  // P_e of the face's elements; a row (scratch)
};

// series/caisson_force_variants.csv: the control-volume force of each [[breakwater.force.variant]] [N/m].
class CaissonVariantsProbe final : public SeriesProbe {
 public:
  CaissonVariantsProbe(const fs::path& dir, const Scene& scene, bool resume)
      : SeriesProbe(dir / "caisson_force_variants.csv", columns(scene), resume) {
    for (const CaissonFace& f : scene.caisson_variants)
      variants_.emplace_back(f, TaitEos(scene.sph.rho0, scene.sph.c0));
  }
  void sample(const ProbeInput& in) override {
    row_.assign(1, in.clock.t);
    for (const ControlVolumeIntegrator& v : variants_) row_.push_back(v.evaluate(in.stepper.particles(), elements_));
    series_.row(row_);
  }

 private:
  static std::vector<std::string> columns(const Scene& scene) {
    std::vector<std::string> cols{"t"};
    for (const CaissonFace& f : scene.caisson_variants)
      cols.push_back(fmt::format("l{:.5f}_d{:.5f}_dy{:.5f}", f.l_int, f.d_int, f.dy));
    return cols;
  }
  std::vector<ControlVolumeIntegrator> variants_;
  std::vector<double> elements_, row_;
};

}  // namespace

std::vector<std::unique_ptr<Probe>> make_probes(const Case& c, const Scene& scene, const Stepper& stepper,
                                                const fs::path& dir, bool resume) {
  const fs::path series = dir / "series";
  std::vector<std::unique_ptr<Probe>> probes;
  probes.push_back(std::make_unique<DiagnosticsProbe>(series, resume));
  if (!c.gauges.empty()) probes.push_back(std::make_unique<GaugeProbe>(series, c, scene.sph.z_swl, resume));
  if (!c.pressure_probes.empty()) probes.push_back(std::make_unique<PressureProbe>(series, c, resume));
  if (stepper.piston()) probes.push_back(std::make_unique<PaddleProbe>(series, resume));
  if (scene.caisson) probes.push_back(std::make_unique<CaissonProbe>(dir, scene, resume));
  if (!scene.caisson_variants.empty()) probes.push_back(std::make_unique<CaissonVariantsProbe>(series, scene, resume));
  return probes;
}

}  // namespace wavesph
