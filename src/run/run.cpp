#include "run/run.hpp"

#include <omp.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/stepper.hpp"
#include "io/build_id.hpp"
#include "io/checkpoint.hpp"
#include "io/formulas_report.hpp"
#include "io/geometry.hpp"
#include "physics/piston.hpp"
#include "physics/second_order_waves.hpp"
#include "physics/solver_registry.hpp"
#include "run/run_log.hpp"
#include "run/run_observer.hpp"
#include "run/stop_signal.hpp"

namespace fs = std::filesystem;

namespace wavesph {

int resolve_threads(int requested) {
  // More threads than cores only make OpenMP's barriers spin (the results are the same bits for any
  // count): 4 × the processors leaves room for a scheduler that reports fewer than the run may use, and
  // refuses a slip such as --threads 100000, whose thread stacks exhaust the process before it starts.
  const int limit = 4 * omp_get_num_procs();
  if (requested < 0 || requested > limit) {
    throw InputError(
        fmt::format("--threads: {} is not in [1, {}] (4 × the {} processors)", requested, limit, omp_get_num_procs()));
  }
  if (requested > 0) omp_set_num_threads(requested);
  const int n = omp_get_max_threads();
  if (n > limit) {
    throw InputError(
        fmt::format("OMP_NUM_THREADS: {} threads is more than {} (4 × the {} processors); give "
                    "--threads N",
                    n, limit, omp_get_num_procs()));
  }
  return n;
}

namespace {

// A directory holds a run once its case.toml is there: run_case writes it last of the start, so that a
// start that is refused or fails leaves nothing that blocks the next one.
void prepare_directory(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  if (fs::exists(dir / "case.toml") && !overwrite) {
    throw InputError(
        fmt::format("{} holds an earlier run (case.toml); choose another -o DIR or pass "
                    "--overwrite",
                    dir.string()));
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
void log_header(RunLog& log, const Case& c, const Scene& scene, const Stepper& stepper, int threads, double t_end,
                const fs::path& dir) {
  log.line(fmt::format("wavesph {} | case {} ({}) | {} threads", build_id(), c.name, c.file, threads));
  log.line(fmt::format("{} fluid + {} wall particles, dx = {:g} m, h = {:.4g} m, c0 = {:.4g} m/s, d = {:.4g} m | {}",
                       scene.n_fluid, scene.n_wall, scene.sph.dx, scene.sph.h, scene.sph.c0, scene.sph.depth,
                       stepper.describe()));
  if (scene.lattice_shift > 0) {
    log.line(
        fmt::format("dummy walls: horizontal and vertical segments moved onto the fluid's lattice, by up to "
                    "{:.3g} mm",
                    1e3 * scene.lattice_shift));
  }
  log.line(fmt::format("running to t = {:g} s into {}", t_end, dir.string()));
  if (scene.piston) {
    const PistonParams& pp = *scene.piston;
    log.line(fmt::format(
        "piston at x = {:g} m: H = {:g} m, T = {:g} s, d = {:.4g} m → L = {:.4g} m, kd = {:.4g}, "
        "stroke S = {:.4g} m{}{}, ramp {:g} s, absorption {}",
        pp.x0, pp.wave.height, pp.wave.period, pp.wave.depth, pp.wave.length, pp.wave.kd, pp.wave.stroke,
        pp.height_factor != 1.0 ? ", " + height_factor_text(pp) : std::string(),
        pp.order == 2
            ? fmt::format(", second order (Madsen's X2 = {:.3g} mm)", 1e3 * madsen_second_order_amplitude(pp.wave))
            : std::string(),
        pp.ramp,
        pp.absorption ? fmt::format("on (η at {:.4g} m in front, drift time {:g} s)", pp.gauge_offset, pp.drift_time)
                      : std::string("off")));
  }
}

// The time loop of a new or resumed run, from `clock` to t_end (or the step limit, or a signal); the
// last checkpoint is written before the final samples (so that a resumed run drops them and continues
// as if it had not stopped), and at t_end before the last step (RunObserver::before_last_step).
RunSummary drive(const Scene& scene, Stepper& stepper, RunObserver& obs, RunLog& log, RunSummary sum, double t_end,
                 const fs::path& dir) {
  Clock& clock = sum.clock;
  const std::uint64_t first_step = clock.step;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run_time_loop(stepper, clock, t_end, obs);
    obs.final_checkpoint(clock);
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
  sum.stop_signal = stop_signal();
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
  log.line(
      fmt::format("done: t = {:.6g} s, {} steps in {:.2f} s ({:.3g} particle-steps/s, {} threads), "
                  "{} particles lost over the top",
                  clock.t, steps, sum.wall_seconds, sum.particle_steps_per_second, sum.threads, clock.n_lost));
  if (scene.caisson) {
    log.line(fmt::format("overtopping: {} particles, {:.6g} m³ per metre of breakwater", clock.n_overtopped,
                         clock.overtopped_volume));
  }
  return sum;
}

// The resolved case without what may change between a run and its resumption (the end time, the CFL
// number and the checkpoint keys), as text. A new CFL number changes the time step from the resumption on
// and nothing of the state: the way on for a run stopped by an impact (a particle through a wall), from
// its last checkpoint instead of from t = 0 (notes/flume_decay.md §31).
std::string physics_of(const Case& c) {
  toml::table t = c.resolved;
  t.erase("checkpoint");
  if (toml::table* time = t["time"].as_table()) time->erase("end");
  if (toml::table* numerics = t["numerics"].as_table()) numerics->erase("cfl");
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
  RunLog log((dir / "log.txt").string(), opt.console);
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
  RunLog log((dir / "log.txt").string(), opt.console);
  remove_temporary_files(dir.string());
  const auto warn = [&](const std::string& w) {
    log.line(fmt::format("warning: {}", w), false);
    if (opt.console) std::fprintf(opt.console, "wavesph: warning: %s\n", w.c_str());
  };
  Checkpoint ck = newest_valid_checkpoint(dir.string(), warn, opt.any_build ? BuildCheck::kAny : BuildCheck::kSame);
  if (ck.build() != build_id()) {
    warn(
        fmt::format("{} was written by build '{}'; this is '{}': the run goes on, but from here its bits may "
                    "differ from an uninterrupted run's",
                    ck.path(), ck.build(), build_id()));
  }
  const Case at_checkpoint = parse_case(ck.case_text(), ck.path());
  if (physics_of(at_checkpoint) != physics_of(c)) {
    throw InputError(
        fmt::format("{}: the case is no longer the one of checkpoint {} (only time.end, numerics.cfl and "
                    "[checkpoint] may change between a run and its resumption)",
                    (dir / "case.toml").string(), ck.path()));
  }
  if (at_checkpoint.sph.cfl != c.sph.cfl) {
    warn(
        fmt::format("numerics.cfl is {:g} in {}, {:g} in checkpoint {}: the run goes on with the new time step; "
                    "from here its bits are those of neither case run from the start",
                    c.sph.cfl, (dir / "case.toml").string(), at_checkpoint.sph.cfl, ck.path()));
  }
  const double t_end = opt.end_time.value_or(c.t_end);
  {
    Clock at;
    ck.restore([&](StateVisitor& v) { at.visit_state(v); });
    if (t_end < at.t - end_time_tolerance(t_end)) {
      throw InputError(
          fmt::format("{} = {:g} s is before the time of the checkpoint {} (t = {:.6g} s): a run "
                      "cannot go back; resume to a later time",
                      opt.end_time ? "--end-time" : "time.end", t_end, ck.path(), at.t));
    }
  }
  Scene scene = build_scene(c);
  auto stepper = make_wcsph_solver(std::move(ck.particles()), scene.sph, scene.grid, scene.piston);
  for (Kind k : stepper->particles().kind) (k == Kind::kFluid ? sum.n_fluid : sum.n_wall)++;
  scene.n_fluid = sum.n_fluid;
  scene.n_wall = sum.n_wall;
  log_header(log, c, scene, *stepper, sum.threads, t_end, dir);
  RunObserver obs(c, scene, *stepper, dir, log, opt.console, t_end, opt.max_steps, true);
  ck.restore([&](StateVisitor& v) {
    sum.clock.visit_state(v);
    stepper->visit_state(v);
    obs.visit_state(v);
  });
  // The step the checkpoint proposed for the next step is cfl·min(…) (wcsph_solver.hpp): under a new CFL
  // number, in proportion.
  sum.clock.dt_next *= c.sph.cfl / at_checkpoint.sph.cfl;
  obs.restore_outputs();
  obs.start(sum.clock, ck.path());
  log.line(fmt::format("resumed from {} at t = {:.6g} s, step {}", ck.path(), sum.clock.t, sum.clock.step));
  return drive(scene, *stepper, obs, log, sum, t_end, dir);
}

}  // namespace wavesph
