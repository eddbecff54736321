#include "run/run_observer.hpp"

#include <numbers>

#include <fmt/format.h>

#include "io/checkpoint.hpp"
#include "physics/piston.hpp"
#include "run/stop_signal.hpp"

namespace fs = std::filesystem;

namespace wavesph {
namespace {

// The scales of the monitor's bounds. The paddle's power per metre is bounded by twice the hydrostatic
// thrust of a water column d + H high, ρ0 g (d + H)², times twice its largest target speed πS/T (the
// absorption adds to the target motion).
MonitorScale monitor_scale(const Case& c, const Scene& scene) {
  MonitorScale m{.rho0 = scene.sph.rho0,
                 .c0 = scene.sph.c0,
                 .dt_rest = scene.sph.rest_step(),
                 .gravity = c.gravity,
                 .z_bed = c.z_bed()};
  if (scene.piston) {
    const LinearWave& w = scene.piston->wave;
    const double column = w.depth + w.height;
    m.paddle_power = scene.sph.rho0 * c.gravity * column * column * 2.0 * std::numbers::pi * w.stroke *
                     scene.piston->height_factor / w.period;
  }
  return m;
}

}  // namespace

RunObserver::RunObserver(const Case& c, const Scene& scene, Stepper& stepper, const fs::path& dir, RunLog& log,
                         std::FILE* console, double t_end, std::optional<std::uint64_t> max_steps, bool resume)
    : c_(c),
      t_end_(t_end),
      case_text_(resolved_toml(c)),
      stepper_(stepper),
      dir_(dir),
      log_(log),
      events_((dir / "series" / "events.csv").string(),
              {"t", "step", "event", "severity", "particle", "x", "z", "value", "limit", "message"}, resume),
      monitor_(c.monitor, monitor_scale(c, scene), stepper.particles()),
      probes_(make_probes(c, scene, stepper, dir, resume)),
      xdmf_((dir / "snapshots" / "particles.xdmf").string()),
      progress_(t_end, console),
      log_progress_(t_end, nullptr, 10.0),
      max_steps_(max_steps) {
  series_.interval = c.series_interval;
  snapshots_.interval = c.snapshot_interval;
  checkpoints_.interval = c.checkpoint.interval;
  checkpoints_.next = 1;  // not at t = 0
  series_files_.push_back(&events_);
  for (const std::unique_ptr<Probe>& p : probes_) {
    for (CsvSeries* f : p->files()) series_files_.push_back(f);
  }
  series_bytes_.resize(series_files_.size());
}

void RunObserver::after_step(const Clock& clock) {
  for (const NumericalEvent& e : monitor_.check(stepper_.particles(), clock)) record(e);
  output(clock, false);
  const double wall = c_.checkpoint.wall_interval;
  const bool due =
      checkpoints_.due(clock.t) ||
      (wall > 0 &&
       std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_wall_).count() >= wall);
  // At t_end the end's checkpoint precedes this last, shortened step (before_last_step).
  if (due && !at_end(clock)) checkpoint(clock);
  progress_.update(clock.t, clock.step);
  const std::string line = log_progress_.update(clock.t, clock.step);
  if (!line.empty()) log_.line(line, false);
}

bool RunObserver::stop_requested() {
  if ((max_steps_ && last_step_ - first_step_ >= *max_steps_) || stop_signal() != 0) return true;
  if (last_step_ % 100 == 0) {  // DIR/stop, looked for every 100 steps
    std::error_code ec;
    stop_file_ = fs::exists(dir_ / "stop", ec);
  }
  return stop_file_;
}

void RunObserver::start(const Clock& clock, std::string checkpoint) {
  first_step_ = last_step_ = last_checkpoint_step_ = clock.step;
  last_checkpoint_ = std::move(checkpoint);
  last_checkpoint_wall_ = std::chrono::steady_clock::now();
}

void RunObserver::visit_state(StateVisitor& v) {
  monitor_.visit_state(v);
  v.value("output/series_next", series_.next);
  v.value("output/snapshot_next", snapshots_.next);
  v.value("output/checkpoint_next", checkpoints_.next);
  v.value("output/last_series_step", last_series_step_);
  v.value("output/last_snapshot_step", last_snapshot_step_);
  v.value("output/snapshot_count", snapshot_count_);
  v.values("output/snapshot_time", snapshot_time_);
  v.values("output/snapshot_particles", snapshot_particles_);
  for (const std::unique_ptr<Probe>& p : probes_) p->visit_state(v);
  for (std::size_t i = 0; i < series_files_.size(); ++i) {
    v.value(fmt::format("output/bytes/{}", fs::path(series_files_[i]->path()).filename().string()), series_bytes_[i]);
  }
}

void RunObserver::restore_outputs() {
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

void RunObserver::checkpoint(const Clock& clock) {
  checkpoints_.advance(clock.t);
  if (clock.step == last_checkpoint_step_ && !last_checkpoint_.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < series_files_.size(); ++i) {
    series_files_[i]->sync();
    series_bytes_[i] = series_files_[i]->size();
  }
  Clock state = clock;
  last_checkpoint_ = write_checkpoint(
      dir_.string(), clock.step, stepper_.particles(), case_text_,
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

void RunObserver::final_checkpoint(const Clock& clock) {
  if (at_end(clock) && last_checkpoint_step_ + 1 == clock.step && !last_checkpoint_.empty()) return;
  checkpoint(clock);
}

bool RunObserver::at_end(const Clock& clock) const { return t_end_ - clock.t <= end_time_tolerance(t_end_); }

void RunObserver::output(const Clock& clock, bool final) {
  last_step_ = clock.step;
  if (series_.due(clock.t) || (final && clock.step != last_series_step_)) {
    const ProbeInput in{clock, stepper_, monitor_.diagnostics()};  // of this state: after_step checked it
    for (const std::unique_ptr<Probe>& p : probes_) p->sample(in);
    last_series_step_ = clock.step;
    series_.advance(clock.t);
  }
  if (snapshots_.due(clock.t) || (final && snapshots_.interval > 0 && clock.step != last_snapshot_step_)) {
    write_snapshot_now(clock, snapshot_name(snapshot_count_++));
    snapshots_.advance(clock.t);
  }
}

void RunObserver::write_snapshot_now(const Clock& clock, const std::string& name) {
  const Particles& s = stepper_.particles();
  write_snapshot((dir_ / "snapshots" / name).string(), s, clock.t, clock.step);
  if (name.rfind("snapshot_", 0) == 0) {
    xdmf_.add(name, clock.t, s.size(), s);
    snapshot_time_.push_back(clock.t);
    snapshot_particles_.push_back(static_cast<double>(s.size()));
  }
  last_snapshot_step_ = clock.step;
}

void RunObserver::record(const NumericalEvent& e) {
  log_.line(fmt::format("{}: {}", e.fatal ? "error" : "warning", e.message), !e.fatal);
  const auto num = [](double v) { return fmt::format("{:.17g}", v); };
  events_.row(std::vector<std::string>{num(e.t), std::to_string(e.step), e.name, e.fatal ? "fatal" : "warning",
                                       std::to_string(e.particle), num(e.x), num(e.z), num(e.value), num(e.limit),
                                       e.message});
}

std::string RunObserver::snapshot_name(std::uint64_t i) { return fmt::format("snapshot_{:06}.h5", i); }

}  // namespace wavesph
