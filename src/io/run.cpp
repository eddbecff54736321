#include "io/run.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/stepper.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_series.hpp"
#include "io/geometry.hpp"
#include "io/hdf5_snapshot.hpp"
#include "io/progress.hpp"
#include "physics/diagnostics.hpp"
#include "physics/invariant_monitor.hpp"
#include "physics/solver_registry.hpp"

#include "build_id.hpp"  // generated: WAVESPH_BUILD_ID (src/build_id.cmake)

namespace fs = std::filesystem;

namespace wavesph {

std::string build_id() { return WAVESPH_BUILD_ID; }

namespace {
volatile std::sig_atomic_t g_stop_signal = 0;
// The first SIGINT/SIGTERM asks the loop to stop; a second one stops the process at once.
extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
  std::signal(sig, SIG_DFL);
}
}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

int resolve_threads(int requested) {
  // More threads than cores only make OpenMP's barriers spin (the results are the same bits for any
  // count): 4 × the processors leaves room for a scheduler that reports fewer than the run may use, and
  // refuses a slip such as --threads 100000, whose thread stacks exhaust the process before it starts.
  const int limit = 4 * omp_get_num_procs();
  if (requested < 0 || requested > limit) {
    throw InputError(fmt::format("--threads: {} is not in [1, {}] (4 × the {} processors)", requested, limit,
                                 omp_get_num_procs()));
  }
  if (requested > 0) omp_set_num_threads(requested);
  const int n = omp_get_max_threads();
  if (n > limit) {
    throw InputError(fmt::format("OMP_NUM_THREADS: {} threads is more than {} (4 × the {} processors); give "
                                 "--threads N", n, limit, omp_get_num_procs()));
  }
  return n;
}

namespace {

class Log {
 public:
  Log(const std::string& path, std::FILE* console) : out_(path, std::ios::app), console_(console) {
    if (!out_) throw OutputError(fmt::format("cannot open {}", path));
  }
  void line(const std::string& s, bool echo = true) {
    out_ << s << '\n';
    out_.flush();
    if (echo && console_) std::fprintf(console_, "%s\n", s.c_str());
  }

 private:
  std::ofstream out_;
  std::FILE* console_;
};

// Samples due at t: the first step at or after k·interval writes sample k.
struct Schedule {
  double interval = 0;  // 0 = never
  std::uint64_t next = 0;
  bool due(double t) const { return interval > 0 && t >= next * interval * (1.0 - 1e-12); }
  void advance(double t) {
    while (due(t)) ++next;
  }
};

// The scales of the monitor's bounds. The paddle's power per metre is bounded by twice the hydrostatic
// thrust of a water column d + H high, ρ0 g (d + H)², times twice its largest target speed πS/T (the
// absorption adds to the target motion).
MonitorScale monitor_scale(const Case& c, const Scene& scene) {
  MonitorScale m{.rho0 = scene.sph.rho0, .c0 = scene.sph.c0, .dt_rest = scene.sph.rest_step(),
                 .gravity = c.gravity, .z_bed = c.z_bed()};
  if (scene.piston) {
    const LinearWave& w = scene.piston->wave;
    const double column = w.depth + w.height;
    m.paddle_power = scene.sph.rho0 * c.gravity * column * column * 2.0 * std::numbers::pi * w.stroke / w.period;
  }
  return m;
}

class RunObserver final : public StepObserver {
 public:
  // `resume`: the series files exist and are continued (after restore_outputs).
  RunObserver(const Case& c, const Scene& scene, Stepper& stepper, const fs::path& dir, Log& log,
              std::FILE* console, double t_end, std::optional<std::uint64_t> max_steps, bool resume)
      : c_(c), case_text_(resolved_toml(c)), stepper_(stepper), z_swl_(scene.sph.z_swl), dir_(dir), log_(log),
        diag_((dir / "series" / "diagnostics.csv").string(),
              {"t", "step", "dt", "n_fluid", "n_wall", "mass", "e_kin", "e_pot", "rho_min", "rho_max", "n_lost",
               "x_max", "z_max", "v_max", "n_overtopped", "overtopping"}, resume),
        events_((dir / "series" / "events.csv").string(),
                {"t", "step", "event", "severity", "particle", "x", "z", "value", "limit", "message"}, resume),
        monitor_(c.monitor, monitor_scale(c, scene), stepper.particles()),
        xdmf_((dir / "snapshots" / "particles.xdmf").string()), progress_(t_end, console),
        log_progress_(t_end, nullptr, 10.0),
        max_steps_(max_steps) {
    series_.interval = c.series_interval;
    snapshots_.interval = c.snapshot_interval;
    checkpoints_.interval = c.checkpoint.interval;
    checkpoints_.next = 1;  // not at t = 0
    if (!c.gauges.empty()) {
      std::vector<std::string> cols{"t"};
      for (const GaugeSpec& g : c.gauges) cols.push_back(g.name);
      gauges_.emplace((dir / "series" / "gauges.csv").string(), cols, resume);
    }
    if (scene.caisson) {
      integrator_.emplace(*scene.caisson, TaitEos(scene.sph.rho0, scene.sph.c0));
      force_.emplace((dir / "series" / "caisson_force.csv").string(),
                     std::vector<std::string>{"t", "force_cv", "force_wall"}, resume);
      std::vector<std::string> cols{"t"};
      for (double z : integrator_->element_z()) cols.push_back(fmt::format("p@{:.5f}", z));
      pressure_.emplace((dir / "series" / "caisson_pressure.csv").string(), cols, resume);
    }
    if (!scene.caisson_variants.empty()) {
      std::vector<std::string> cols{"t"};
      for (const CaissonFace& f : scene.caisson_variants) {
        variants_.emplace_back(f, TaitEos(scene.sph.rho0, scene.sph.c0));
        cols.push_back(fmt::format("l{:.5f}_d{:.5f}_dy{:.5f}", f.l_int, f.d_int, f.dy));
      }
      variant_force_.emplace((dir / "series" / "caisson_force_variants.csv").string(), cols, resume);
    }
    if (stepper.piston()) {
      paddle_.emplace((dir / "series" / "paddle.csv").string(),
                      std::vector<std::string>{"t", "position", "velocity", "absorption_velocity", "eta_paddle",
                                               "eta_target"}, resume);
    }
    for (std::optional<CsvSeries>* o : {&gauges_, &paddle_, &force_, &pressure_, &variant_force_}) {
      if (*o) series_files_.push_back(&**o);
    }
    series_files_.insert(series_files_.begin(), {&diag_, &events_});
    series_bytes_.resize(series_files_.size());
  }

  void after_step(const Clock& clock) override {
    for (const NumericalEvent& e : monitor_.check(stepper_.particles(), clock)) record(e);
    output(clock, false);
    const double wall = c_.checkpoint.wall_interval;
    if (checkpoints_.due(clock.t) ||
        (wall > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_wall_).count() >= wall)) {
      checkpoint(clock);
    }
    progress_.update(clock.t, clock.step);
    const std::string line = log_progress_.update(clock.t, clock.step);
    if (!line.empty()) log_.line(line, false);
  }
  bool stop_requested() override {
    if ((max_steps_ && last_step_ - first_step_ >= *max_steps_) || g_stop_signal != 0) return true;
    if (last_step_ % 100 == 0) {  // DIR/stop, looked for every 100 steps
      std::error_code ec;
      stop_file_ = fs::exists(dir_ / "stop", ec);
    }
    return stop_file_;
  }
  bool stopped_by_file() const { return stop_file_; }

  // The loop starts (or resumes) at clock.
  void start(const Clock& clock, std::string checkpoint = {}) {
    first_step_ = last_step_ = last_checkpoint_step_ = clock.step;
    last_checkpoint_ = std::move(checkpoint);
    last_checkpoint_wall_ = std::chrono::steady_clock::now();
  }

  // Everything a resumed run needs of the outputs: their schedules and counters, the snapshot index, the
  // length of every series file.
  void visit_state(StateVisitor& v) {
    monitor_.visit_state(v);
    v.value("output/series_next", series_.next);
    v.value("output/snapshot_next", snapshots_.next);
    v.value("output/checkpoint_next", checkpoints_.next);
    v.value("output/last_series_step", last_series_step_);
    v.value("output/last_snapshot_step", last_snapshot_step_);
    v.value("output/snapshot_count", snapshot_count_);
    v.value("output/max_force", max_force_);
    v.values("output/snapshot_time", snapshot_time_);
    v.values("output/snapshot_particles", snapshot_particles_);
    for (std::size_t i = 0; i < series_files_.size(); ++i) {
      v.value(fmt::format("output/bytes/{}", fs::path(series_files_[i]->path()).filename().string()), series_bytes_[i]);
    }
  }

  // After visit_state restored the counters: the series cut back to their length at the checkpoint (no
  // row twice, none missing), the snapshot index to its snapshots, later snapshot files removed.
  void restore_outputs() {
    for (std::size_t i = 0; i < series_files_.size(); ++i) series_files_[i]->truncate(series_bytes_[i]);
    std::vector<XdmfIndex::Entry> entries;
    for (std::size_t i = 0; i < snapshot_time_.size(); ++i) {
      entries.push_back({snapshot_name(i), snapshot_time_[i], static_cast<std::size_t>(snapshot_particles_[i])});
    }
    xdmf_.assign(std::move(entries), stepper_.particles());
    std::error_code ec;
    for (std::uint64_t i = snapshot_count_; fs::exists(dir_ / "snapshots" / snapshot_name(i), ec); ++i) {
      fs::remove(dir_ / "snapshots" / snapshot_name(i), ec);
    }
  }

  // Writes a checkpoint of the state after the step just taken (unless one is there already); the monitor
  // has checked that state (after_step), so a checkpoint is never of a state that is not physical.
  void checkpoint(const Clock& clock) {
    checkpoints_.advance(clock.t);
    if (clock.step == last_checkpoint_step_ && !last_checkpoint_.empty()) return;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < series_files_.size(); ++i) {
      series_files_[i]->sync();
      series_bytes_[i] = series_files_[i]->size();
    }
    Clock state = clock;
    last_checkpoint_ = write_checkpoint(dir_.string(), clock.step, stepper_.particles(), case_text_,
                                        [&](StateVisitor& v) {
                                          state.visit_state(v);
                                          stepper_.visit_state(v);
                                          visit_state(v);
                                        },
                                        c_.checkpoint.keep);
    last_checkpoint_step_ = clock.step;
    last_checkpoint_wall_ = std::chrono::steady_clock::now();
    std::error_code ec;
    log_.line(fmt::format("checkpoint at t = {:.6g} s, step {}: {} ({:.3g} MB in {:.3g} s)", clock.t, clock.step,
                          fs::relative(last_checkpoint_, dir_, ec).string(),
                          static_cast<double>(fs::file_size(last_checkpoint_, ec)) / 1e6,
                          std::chrono::duration<double>(last_checkpoint_wall_ - t0).count()),
              false);
  }
  const std::string& last_checkpoint() const { return last_checkpoint_; }

  // Writes the samples due at clock.t (all of them when `final`).
  void output(const Clock& clock, bool final) {
    last_step_ = clock.step;
    if (series_.due(clock.t) || (final && clock.step != last_series_step_)) {
      write_series(clock);
      series_.advance(clock.t);
    }
    if (snapshots_.due(clock.t) || (final && snapshots_.interval > 0 && clock.step != last_snapshot_step_)) {
      write_snapshot_now(clock, snapshot_name(snapshot_count_++));
      snapshots_.advance(clock.t);
    }
  }

  void write_snapshot_now(const Clock& clock, const std::string& name) {
    const Particles& s = stepper_.particles();
    write_snapshot((dir_ / "snapshots" / name).string(), s, clock.t, clock.step);
    if (name.rfind("snapshot_", 0) == 0) {
      xdmf_.add(name, clock.t, s.size(), s);
      snapshot_time_.push_back(clock.t);
      snapshot_particles_.push_back(static_cast<double>(s.size()));
    }
    last_snapshot_step_ = clock.step;
  }

  void finish() { progress_.finish(); }

  // An event of the monitor or the solver: a line in the log (on the console too) and a row of events.csv.
  void record(const NumericalEvent& e) {
    log_.line(fmt::format("{}: {}", e.fatal ? "error" : "warning", e.message), !e.fatal);
    const auto num = [](double v) { return fmt::format("{:.17g}", v); };
    events_.row(std::vector<std::string>{num(e.t), std::to_string(e.step), e.name, e.fatal ? "fatal" : "warning",
                                         std::to_string(e.particle), num(e.x), num(e.z), num(e.value), num(e.limit),
                                         e.message});
  }

 private:
  static std::string snapshot_name(std::uint64_t i) { return fmt::format("snapshot_{:06}.h5", i); }

  void write_series(const Clock& clock) {
    const Diagnostics& d = monitor_.diagnostics();  // of this state: after_step checked it
    diag_.row({clock.t, static_cast<double>(clock.step), clock.dt, static_cast<double>(d.n_fluid),
               static_cast<double>(d.n_wall), d.mass, d.e_kin, d.e_pot, d.rho_min, d.rho_max,
               static_cast<double>(clock.n_lost), d.x_max, d.z_max, d.v_max, static_cast<double>(clock.n_overtopped),
               clock.overtopped_volume});
    if (gauges_) {
      std::vector<double> row{clock.t};
      for (const GaugeSpec& g : c_.gauges) row.push_back(stepper_.surface_level(g.x) - z_swl_);
      gauges_->row(row);
    }
    if (integrator_) {
      const Particles& s = stepper_.particles();
      // The row: t, then P_e written straight after it by the integrator.
      pressure_row_.resize(1);
      pressure_row_[0] = clock.t;
      const double f_cv = integrator_->evaluate(s, pressure_buf_);
      pressure_row_.insert(pressure_row_.end(), pressure_buf_.begin(), pressure_buf_.end());
      force_->row({clock.t, f_cv, clock.step > 0 ? caisson_wall_reaction(s) : 0.0});  // no forces before the first step
      if (f_cv > max_force_) {
        // The particles at the largest force so far (for the report's picture of the largest impact).
        max_force_ = f_cv;
        const fs::path file = dir_ / "snapshots" / "max_force.h5", tmp = dir_ / "snapshots" / "max_force.h5.tmp";
        write_snapshot(tmp.string(), s, clock.t, clock.step);
        fs::rename(tmp, file);  // never a half-written picture
      }
      pressure_->row(pressure_row_);
    }
    if (variant_force_) {
      std::vector<double> row{clock.t};
      for (const ControlVolumeIntegrator& v : variants_) row.push_back(v.evaluate(stepper_.particles(), pressure_buf_));
      variant_force_->row(row);
    }
    if (const Piston* p = stepper_.piston()) {
      // η measured at the start of the last step, the position and velocity at its end.
      const PistonState& st = p->state();
      paddle_->row({clock.t, p->position(clock.t), p->velocity(clock.t), st.u_c, st.eta_measured,
                    p->target_eta(st.t)});
    }
    last_series_step_ = clock.step;
  }

  const Case& c_;
  std::string case_text_;  // the resolved case, stored in checkpoints
  Stepper& stepper_;
  double z_swl_;  // still-water level: gauges report η = z_s − z_swl
  fs::path dir_;
  Log& log_;
  CsvSeries diag_;
  CsvSeries events_;         // the monitor's and the solver's events
  InvariantMonitor monitor_;
  std::optional<CsvSeries> gauges_, paddle_;  // only when the scene has gauges / a wavemaker
  std::optional<ControlVolumeIntegrator> integrator_;  // only with a caisson
  std::optional<CsvSeries> force_, pressure_;
  std::vector<ControlVolumeIntegrator> variants_;  // [[breakwater.force.variant]]
  double max_force_ = 0;  // largest force_cv so far [N/m]
  std::optional<CsvSeries> variant_force_;
  std::vector<double> pressure_buf_, pressure_row_;  // P_e of one integrator; t and P_e (scratch)
  XdmfIndex xdmf_;
  Progress progress_;
  Progress log_progress_;  // a plain line into the log every 10 s
  std::optional<std::uint64_t> max_steps_;
  Schedule series_, snapshots_, checkpoints_;
  std::uint64_t first_step_ = 0, last_step_ = 0;
  std::uint64_t last_series_step_ = ~0ull, last_snapshot_step_ = ~0ull;
  std::uint64_t snapshot_count_ = 0;
  std::vector<double> snapshot_time_, snapshot_particles_;  // of the snapshots in the index [s], [-]
  std::vector<CsvSeries*> series_files_;                     // every series written
  std::vector<std::uint64_t> series_bytes_;                  // their lengths at the last checkpoint [B]
  std::uint64_t last_checkpoint_step_ = 0;
  std::chrono::steady_clock::time_point last_checkpoint_wall_;
  bool stop_file_ = false;
  std::string last_checkpoint_;
};

// A directory holds a run once its case.toml is there: run_case writes it last of the start, so that a
// start that is refused or fails leaves nothing that blocks the next one.
void prepare_directory(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  if (fs::exists(dir / "case.toml") && !overwrite) {
    throw InputError(fmt::format("{} holds an earlier run (case.toml); choose another -o DIR or pass "
                                 "--overwrite", dir.string()));
  }
  if (overwrite) {
    fs::remove_all(dir / "series", ec);
    fs::remove_all(dir / "snapshots", ec);
    fs::remove_all(dir / "checkpoints", ec);
    fs::remove(dir / "log.txt", ec);
    fs::remove(dir / "case.toml", ec);
  }
  for (const char* sub : {"series", "snapshots"}) {
    fs::create_directories(dir / sub, ec);
    if (ec) throw OutputError(fmt::format("cannot create {}: {}", (dir / sub).string(), ec.message()));
  }
}

// The log's header: build, case, threads, particles, policies, the wavemaker.
void log_header(Log& log, const Case& c, const Scene& scene, const Stepper& stepper, int threads, double t_end,
                const fs::path& dir) {
  log.line(fmt::format("wavesph {} | case {} ({}) | {} threads", build_id(), c.name, c.file, threads));
  log.line(fmt::format("{} fluid + {} wall particles, dx = {:g} m, h = {:.4g} m, c0 = {:.4g} m/s, d = {:.4g} m | {}",
                       scene.n_fluid, scene.n_wall, scene.sph.dx, scene.sph.h, scene.sph.c0, scene.sph.depth,
                       stepper.describe()));
  if (scene.lattice_shift > 0) {
    log.line(fmt::format("dummy walls: horizontal and vertical segments moved onto the fluid's lattice, by up to "
                         "{:.3g} mm", 1e3 * scene.lattice_shift));
  }
  log.line(fmt::format("running to t = {:g} s into {}", t_end, dir.string()));
  if (scene.piston) {
    const PistonParams& pp = *scene.piston;
    log.line(fmt::format("piston at x = {:g} m: H = {:g} m, T = {:g} s, d = {:.4g} m → L = {:.4g} m, kd = {:.4g}, "
                         "stroke S = {:.4g} m, ramp {:g} s, absorption {}", pp.x0, pp.wave.height, pp.wave.period,
                         pp.wave.depth, pp.wave.length, pp.wave.kd, pp.wave.stroke, pp.ramp,
                         pp.absorption ? fmt::format("on (η at {:.4g} m in front, drift time {:g} s)",
                                                     pp.gauge_offset, pp.drift_time)
                                       : std::string("off")));
  }
}

// The time loop of a new or resumed run, from `clock` to t_end (or the step limit, or a signal); the
// last checkpoint is written before the final samples (so that a resumed run drops them and continues
// as if it had not stopped).
RunSummary drive(const Scene& scene, Stepper& stepper, RunObserver& obs, Log& log, RunSummary sum,
                 double t_end, const fs::path& dir) {
  Clock& clock = sum.clock;
  const std::uint64_t first_step = clock.step;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run_time_loop(stepper, clock, t_end, obs);
    obs.checkpoint(clock);
    sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    obs.output(clock, true);
  } catch (const NumericalFailure& e) {
    obs.finish();
    try {
      obs.record(e.event);
    } catch (const std::exception&) {
    }
    try {
      obs.write_snapshot_now(clock, "failure.h5");
      log.line(fmt::format("the state at the failure is in {}", (dir / "snapshots" / "failure.h5").string()), false);
    } catch (const std::exception&) {
    }
    throw;
  } catch (const OutputError& e) {
    obs.finish();
    try {
      log.line(fmt::format("error: {}; the run stops (the last checkpoint is {})", e.what(),
                           obs.last_checkpoint().empty() ? "none" : obs.last_checkpoint()),
               false);
    } catch (const std::exception&) {
    }
    throw;
  }
  sum.phases = stepper.times;
  obs.finish();
  sum.checkpoint = obs.last_checkpoint();
  sum.stop_signal = g_stop_signal;
  sum.stop_file = obs.stopped_by_file();
  if (sum.stop_file) {
    std::error_code ec;
    fs::remove(dir / "stop", ec);  // or a resumed run would stop at once
    log.line(fmt::format("stopped by {} at t = {:.6g} s (step {}): continue with `wavesph resume {}`",
                         (dir / "stop").string(), clock.t, clock.step, dir.string()));
  }
  const double n = static_cast<double>(stepper.particles().size());
  const std::uint64_t steps = clock.step - first_step;
  sum.particle_steps_per_second = sum.wall_seconds > 0 ? n * steps / sum.wall_seconds : 0;
  if (sum.stop_signal) {
    log.line(fmt::format("stopped by signal {} at t = {:.6g} s (step {}): continue with `wavesph resume {}`",
                         sum.stop_signal, clock.t, clock.step, dir.string()));
  }
  log.line(fmt::format("done: t = {:.6g} s, {} steps in {:.2f} s ({:.3g} particle-steps/s, {} threads), "
                       "{} particles lost over the top", clock.t, steps, sum.wall_seconds,
                       sum.particle_steps_per_second, sum.threads, clock.n_lost));
  if (scene.caisson) {
    log.line(fmt::format("overtopping: {} particles, {:.6g} m³ per metre of breakwater", clock.n_overtopped,
                         clock.overtopped_volume));
  }
  return sum;
}

// The resolved case without what may change between a run and its resumption (the end time and the
// checkpoint keys), as text.
std::string physics_of(const Case& c) {
  toml::table t = c.resolved;
  t.erase("checkpoint");
  if (toml::table* time = t["time"].as_table()) time->erase("end");
  std::stringstream ss;
  ss << t;
  return ss.str();
}

}  // namespace

RunSummary run_case(const Case& c, const RunOptions& opt) {
  const fs::path dir(opt.out_dir);
  RunSummary sum;
  sum.threads = resolve_threads(opt.threads);  // the thread count and the geometry refused before anything is written
  Scene scene = build_scene(c);
  // A directory this start makes is removed again if the start fails (its case.toml comes last).
  struct Made {
    fs::path dir;
    bool keep = false;
    ~Made() {
      std::error_code ec;
      if (!keep && !dir.empty()) fs::remove_all(dir, ec);
    }
  } made{fs::exists(dir) ? fs::path() : dir};
  prepare_directory(dir, opt.overwrite);
  Log log((dir / "log.txt").string(), opt.console);
  sum.n_fluid = scene.n_fluid;
  sum.n_wall = scene.n_wall;
  const double t_end = opt.end_time.value_or(c.t_end);
  auto stepper = make_wcsph_solver(std::move(scene.particles), scene.sph, scene.grid, scene.piston);
  log_header(log, c, scene, *stepper, sum.threads, t_end, dir);
  RunObserver obs(c, scene, *stepper, dir, log, opt.console, t_end, opt.max_steps, false);
  obs.start(sum.clock);
  obs.output(sum.clock, false);  // the initial state
  {
    std::ofstream out(dir / "case.toml");
    out << resolved_toml(c);
    if (!out.flush()) throw OutputError(fmt::format("cannot write {}", (dir / "case.toml").string()));
  }
  made.keep = true;
  return drive(scene, *stepper, obs, log, sum, t_end, dir);
}

RunSummary resume_run(const RunOptions& opt) {
  const fs::path dir(opt.out_dir);
  RunSummary sum;
  sum.threads = resolve_threads(opt.threads);
  if (!fs::exists(dir / "case.toml")) {
    throw InputError(fmt::format("{}: no case.toml: not a run directory of `wavesph run`", dir.string()));
  }
  const Case c = load_case((dir / "case.toml").string());
  Log log((dir / "log.txt").string(), opt.console);
  remove_temporary_files(dir.string());
  Checkpoint ck = newest_valid_checkpoint(dir.string(), [&](const std::string& w) {
    log.line(fmt::format("warning: {}", w), false);
    if (opt.console) std::fprintf(opt.console, "wavesph: warning: %s\n", w.c_str());
  });
  if (physics_of(parse_case(ck.case_text(), ck.path())) != physics_of(c)) {
    throw InputError(fmt::format("{}: the case is no longer the one of checkpoint {} (only time.end and "
                                 "[checkpoint] may change between a run and its resumption)",
                                 (dir / "case.toml").string(), ck.path()));
  }
  const double t_end = opt.end_time.value_or(c.t_end);
  {
    Clock at;
    ck.restore([&](StateVisitor& v) { at.visit_state(v); });
    if (t_end < at.t - end_time_tolerance(t_end)) {
      throw InputError(fmt::format("{} = {:g} s is before the time of the checkpoint {} (t = {:.6g} s): a run "
                                   "cannot go back; resume to a later time", opt.end_time ? "--end-time" : "time.end",
                                   t_end, ck.path(), at.t));
    }
  }
  Scene scene = build_scene(c);
  auto stepper = make_wcsph_solver(std::move(ck.particles()), scene.sph, scene.grid, scene.piston);
  for (std::uint8_t k : stepper->particles().kind) (k == static_cast<std::uint8_t>(Kind::kFluid) ? sum.n_fluid : sum.n_wall)++;
  scene.n_fluid = sum.n_fluid;
  scene.n_wall = sum.n_wall;
  log_header(log, c, scene, *stepper, sum.threads, t_end, dir);
  RunObserver obs(c, scene, *stepper, dir, log, opt.console, t_end, opt.max_steps, true);
  ck.restore([&](StateVisitor& v) {
    sum.clock.visit_state(v);
    stepper->visit_state(v);
    obs.visit_state(v);
  });
  obs.restore_outputs();
  obs.start(sum.clock, ck.path());
  log.line(fmt::format("resumed from {} at t = {:.6g} s, step {}", ck.path(), sum.clock.t, sum.clock.step));
  return drive(scene, *stepper, obs, log, sum, t_end, dir);
}

}  // namespace wavesph
