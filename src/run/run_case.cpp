#include "run/run_case.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>

#include "analysis/coordination.hpp"
#include "config/config_error.hpp"
#include "config/load_case.hpp"
#include "config/param_table.hpp"
#include "files/atomic_file.hpp"
#include "insertion/particle_csv.hpp"
#include "output/vtu_writer.hpp"
#include "run/checkpoint.hpp"
#include "run/health_check.hpp"
#include "run/progress.hpp"
#include "run/rest_criterion.hpp"
#include "run/run_logs.hpp"
#include "run/stop_signals.hpp"
#include "setup/case_setup.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

// The files that mark a folder as holding a run.
constexpr const char* kRunMarkers[] = {"summary.json", "energy.csv", "particles.pvd"};

void prepare_out_dir(const fs::path& dir, bool overwrite) {
  for (const char* m : kRunMarkers) {
    if (fs::exists(dir / m) && !overwrite) {
      throw ConfigError(
          fmt::format("output folder '{}' already holds a run ({}); choose another "
                      "with --out or pass --overwrite",
                      dir.string(), m));
    }
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw ConfigError(
        fmt::format("cannot create output folder '{}': {}", dir.string(), ec.message()));
  fs::remove(dir / "summary.json");  // a stale summary must not describe this run
}

// The process's peak resident memory so far (getrusage reports KiB on Linux).
std::size_t peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

// Steps between two events of period `interval` (s), at least 1.
std::uint64_t every(double interval, double dt) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / dt)));
}

// The same for an event that may be off (interval 0: 0 steps, never).
std::uint64_t every_or_never(double interval, double dt) {
  return interval > 0.0 ? every(interval, dt) : 0;
}

// The thread count of a run: the option's, else the config's; automatic
// (0) means one thread below a few thousand spheres, where a step is too
// short for the threads' start-up and barriers to pay off.
void set_threads(const CaseConfig& config, const RunOptions& options, std::size_t n) {
  constexpr std::size_t kParticlesPerThread = 2000;
  int threads = options.threads > 0 ? options.threads : config.run.threads;
  if (threads == 0 && n < kParticlesPerThread) threads = 1;
  if (threads > 0) omp_set_num_threads(threads);
}

// The steps between a run's events (0: never).
struct Schedule {
  std::uint64_t total, energy, settle, vtu, checkpoint, trace;

  Schedule(const CaseConfig& c, double dt)
      : total(static_cast<std::uint64_t>(std::ceil(c.run.end_time / dt - 1e-9))),
        energy(every(c.output.energy_interval, dt)),
        settle(every(c.run.settle_check_interval, dt)),
        vtu(every_or_never(c.output.vtu_interval, dt)),
        checkpoint(every_or_never(c.run.checkpoint_interval, dt)),
        trace(static_cast<std::uint64_t>(c.output.trace_every)) {}

  // Where a stretch of steps from `from` ends: at the next event, at most
  // `cap` steps on, at a multiple of 1000 (the wall-clock checkpoint's
  // look), or at `stop_after` (tests).
  [[nodiscard]] std::uint64_t stretch_end(std::uint64_t from, std::uint64_t cap,
                                          std::uint64_t stop_after) const {
    auto next_multiple = [from](std::uint64_t period) { return (from / period + 1) * period; };
    std::uint64_t until = std::min({total, from + cap, next_multiple(1000)});
    for (const std::uint64_t period : {energy, settle, vtu, checkpoint, trace}) {
      if (period > 0) until = std::min(until, next_multiple(period));
    }
    if (stop_after > from) until = std::min(until, stop_after);
    return until;
  }
};

// A run's stepping and its files as it goes: the logs, snapshots,
// checkpoints, health checks, the rest criterion and the progress line.
class RunLoop {
 public:
  RunLoop(const CaseConfig& config, const RunOptions& options, const PreparedCase& prep,
          Simulation& sim, const fs::path& dir, const Checkpoint* resume)
      : config_(config),
        options_(options),
        sim_(sim),
        dir_(dir),
        every_(config, sim.dt()),
        vtu_(dir),
        pe_initial_(resume ? resume->run.pe_initial : sim.energy().potential_gravity),
        rest_(config.run, pe_initial_, resume ? resume->run.rest_hits : 0),
        health_{config.run.max_overlap_fraction, 10.0 * prep.time_step.impact_speed, sim.dt(),
                prep.time_step.safe_dt},
        wall_before_(resume ? resume->run.wall_time : 0.0) {
    if (resume) {  // the logs back to the checkpoint, then appended to
      truncate_log(dir / "energy.csv", sim.time(), 0);
      if (every_.trace > 0) truncate_log(dir / "trace.csv", static_cast<double>(sim.steps()), 0);
      if (!options.quiet) {
        fmt::print(stderr, "finepack: resuming at step {} (t = {:.6g} s)\n", sim.steps(),
                   sim.time());
      }
      vtu_.restore(resume->run.vtu_times, resume->run.vtu_files);
    }
    energy_log_.emplace(dir / "energy.csv", resume != nullptr);
    if (every_.trace > 0) trace_.emplace(dir / "trace.csv", resume != nullptr);
    if (!resume) {
      energy_log_->write(0.0, sim.energy(), sim.last_stats());
      snapshot();
      if (trace_) trace_->write(0, 0.0, sim.particles());
    }
    // The stepping's time and rate, not the first files'.
    progress_.emplace(!options.quiet && config.output.progress, config.run.end_time);
    wall_start_ = std::chrono::steady_clock::now();
  }

  // Steps to end_time or to rest; returns whether at rest. Throws
  // RunInterrupted after a checkpoint on a stop signal, NumericalFailure
  // on an unhealthy state.
  bool step_to_end() {
    // Steps run in stretches that end where anything reads the state (an
    // output, a check, a checkpoint, a look at the signals): inside a
    // stretch the steps are fused (Simulation::advance), with the same
    // results. Stretches stay short enough (about kStretchParticleSteps of
    // work) for a signal or the wall-clock checkpoint to be seen within a
    // second or so.
    constexpr std::uint64_t kStretchParticleSteps = 10'000'000;
    const std::uint64_t cap = std::max<std::uint64_t>(
        1, kStretchParticleSteps / std::max<std::size_t>(sim_.particles().size(), 1));
    double last_wall_checkpoint = 0.0;
    Energy e = sim_.energy();
    while (sim_.steps() < every_.total) {
      const std::uint64_t from = sim_.steps();
      sim_.advance(every_.stretch_end(from, cap, options_.stop_after_steps) - from,
                   config_.run.max_overlap_fraction);
      const std::uint64_t s = sim_.steps();
      const bool energy_due = s % every_.energy == 0;
      const bool settle_due = s % every_.settle == 0;
      if (auto bad = check_overlap(sim_, health_)) fail(*bad);
      if (energy_due || settle_due) {
        e = sim_.energy();
        if (auto bad = check_state(sim_, e, health_)) fail(*bad);
      }
      if (energy_due) energy_log_->write(sim_.time(), e, sim_.last_stats());
      if (trace_ && s % every_.trace == 0) trace_->write(s, sim_.time(), sim_.particles());
      if (every_.vtu && s % every_.vtu == 0 && s < every_.total) snapshot();
      progress_->update(sim_.time(), s, e.kinetic(), sim_.last_stats().contacts);
      if (settle_due && rest_.check(sim_.time(), e)) return true;
      const bool stop =
          StopSignals::requested() || (options_.stop_after_steps && s == options_.stop_after_steps);
      const bool wall_due =
          config_.run.checkpoint_wall_interval > 0.0 && s % 1000 == 0 &&
          wall_elapsed() - last_wall_checkpoint > config_.run.checkpoint_wall_interval;
      if (stop || wall_due || (every_.checkpoint && s % every_.checkpoint == 0)) {
        save();
        if (wall_due) last_wall_checkpoint = wall_elapsed();
      }
      if (stop) {
        progress_->finish();
        throw RunInterrupted(
            fmt::format("stopped at step {} (t = {:.6g} s); the state is saved: continue "
                        "with `finepack run --resume {}`",
                        s, sim_.time(), dir_.string()));
      }
    }
    return false;
  }

  // The wall time of the run so far, earlier invocations of a resumed run included (s).
  [[nodiscard]] double wall_time() const { return wall_before_ + wall_elapsed(); }

  // Ends the progress line; logs the final energy, takes the last snapshot
  // and checkpoint (the final state can be continued too, with a longer
  // end_time).
  void finish(const Energy& e) {
    progress_->finish();
    if (sim_.steps() % every_.energy != 0) energy_log_->write(sim_.time(), e, sim_.last_stats());
    snapshot();
    save();
  }

  [[nodiscard]] std::size_t snapshots() const { return vtu_.count(); }

 private:
  double wall_elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  }

  void snapshot() {
    vtu_.write(sim_.time(), sim_.particles(),
               coordination_numbers(sim_.particles(), sim_.domain()));
  }

  void save() const {
    const std::string config_json = config_to_json(config_).dump();
    const RunBookkeeping run{pe_initial_, rest_.hits(), wall_time(), vtu_.times(), vtu_.files()};
    write_checkpoint(dir_, {config_json, sim_.domain(), sim_.saved_view(), run});
  }

  // On a numerical failure: keep the last state for inspection, say why,
  // and write no summary (the run did not finish). The last good checkpoint
  // stays as it was.
  [[noreturn]] void fail(const std::string& why) {
    progress_->finish();
    write_particle_csv(dir_ / "failed_state.csv", sim_.particles());
    nlohmann::json f{{"error", why}, {"step", sim_.steps()}, {"time_s", sim_.time()}};
    write_file_atomically(dir_ / "failure.json", f.dump(2) + "\n");
    throw NumericalFailure(
        why + fmt::format("\n(last state in {})", (dir_ / "failed_state.csv").string()));
  }

  const CaseConfig& config_;
  const RunOptions& options_;
  Simulation& sim_;
  const fs::path& dir_;
  const Schedule every_;
  PvdSeries vtu_;
  std::optional<EnergyLog> energy_log_;
  std::optional<TraceLog> trace_;
  const double pe_initial_;
  RestCriterion rest_;
  std::optional<Progress> progress_;
  const HealthLimits health_;
  const double wall_before_;
  std::chrono::steady_clock::time_point wall_start_;
};

// What summary.json says of a run besides the packing's measurements.
nlohmann::json run_summary(const CaseConfig& config, const PreparedCase& prep,
                           const Simulation& sim, const Energy& e, double wall, bool settled,
                           bool resumed, std::size_t memory_stepping, std::size_t snapshots) {
  nlohmann::json s;
  s["steps"] = sim.steps();
  s["dt"] = sim.dt();
  s["safe_dt"] = prep.time_step.safe_dt;
  s["simulated_time"] = sim.time();
  s["wall_time_s"] = wall;
  s["particle_steps_per_s"] =
      wall > 0.0 ? static_cast<double>(sim.particles().size()) * sim.steps() / wall : 0.0;
  s["kinetic_energy"] = e.kinetic();
  s["settled"] = settled;
  s["resumed"] = resumed;
  s["contacts"] = sim.last_stats().contacts;
  s["floor_contacts"] = sim.last_stats().floor_contacts;
  s["damping_clamped_contacts"] = sim.last_stats().clamped;
  s["sliding_contacts"] = sim.last_stats().sliding;
  s["neighbor_rebuilds"] = sim.rebuilds();
  s["history_lost"] = sim.history_lost();
  s["vdw_cutoff_m"] = sim.force_settings().material.vdw_cutoff;
  s["size_distribution"] = prep.size_description;
  s["threads"] = omp_get_max_threads();
  s["peak_memory_stepping_bytes"] = memory_stepping;
  s["vtu_snapshots"] = snapshots;
  s["config"] = config_to_json(config);
  s["units"] = {{"box_lengths", "m"},
                {"dt", "s"},
                {"simulated_time", "s"},
                {"wall_time_s", "s"},
                {"kinetic_energy", "J"},
                {"particle_steps_per_s", "1/s"},
                {"porosity", "-"},
                {"peak_memory_stepping_bytes", "B"},
                {"porosity_below_surface", "-"},
                {"surface_height_m", "m"},
                {"bed_depth_small_diameters", "-"},
                {"coordination_number", "-"},
                {"vdw_cutoff_m", "m"}};
  return s;
}

RunResult run_impl(const CaseConfig& config, const RunOptions& options, const Checkpoint* resume) {
  RunResult result;
  result.out_dir = options.out_dir.empty() ? fs::path(config.output.dir) : options.out_dir;
  const fs::path& dir = result.out_dir;
  const bool talk = !options.quiet;

  // Everything that can be wrong with the input fails here, before any
  // file is touched.
  PreparedCase prep = prepare_case(config);
  const std::size_t n = resume ? resume->state.particles.size() : prep.particles.size();
  set_threads(config, options, n);
  if (!resume) prepare_out_dir(dir, options.overwrite);
  if (talk) {
    fmt::print(stderr,
               "finepack: {} particles ({}), box {:.4g} x {:.4g} m, dt {:.4g} s, end {:.4g} s\n", n,
               prep.size_description, prep.domain.lx, prep.domain.ly, prep.forces.dt,
               config.run.end_time);
    if (config.laws.vdw)
      fmt::print(stderr, "finepack: vdW cut-off {:.4g} m\n", prep.forces.material.vdw_cutoff);
  }

  Simulation sim =
      resume ? Simulation(resume->state, resume->domain, prep.forces, prep.neighbor)
             : Simulation(std::move(prep.particles), prep.domain, prep.forces, prep.neighbor);
  // From here to the summary, SIGINT and SIGTERM stop the run at the end
  // of a stretch, with a checkpoint.
  const StopSignals signals;
  RunLoop loop(config, options, prep, sim, dir, resume);
  const bool settled = loop.step_to_end();
  const double wall = loop.wall_time();
  const std::size_t memory_stepping = peak_resident_bytes();  // before the outputs add theirs
  sim.release_stepping_scratch();  // the final files' memory comes from it
  const Energy e = sim.energy();
  loop.finish(e);
  write_particle_csv(dir / "particles.csv", sim.particles());
  const PairSource pairs = [&sim](const PairVisitor& visit) { sim.for_each_pair(visit); };

  nlohmann::json& s = result.summary;
  s["name"] = config.name;
  s["n_particles"] = sim.particles().size();
  s["box_lengths"] = {sim.domain().lx, sim.domain().ly};
  s.update(analyze_state(sim.particles(), sim.domain(), &pairs, config, dir));
  s.update(run_summary(config, prep, sim, e, wall, settled, resume != nullptr, memory_stepping,
                       loop.snapshots()));
  write_file_atomically(dir / "summary.json", s.dump(2) + "\n");
  if (talk) {
    fmt::print(stderr,
               "finepack: {} steps, t = {:.4g} s{}, {:.1f} s wall, {:.3g} particle-steps/s\n",
               sim.steps(), sim.time(), settled ? " (settled)" : "", wall,
               s["particle_steps_per_s"].get<double>());
    fmt::print(stderr, "finepack: porosity {:.4f}, bulk {}, coordination {:.3f}; outputs in {}\n",
               s["porosity"].get<double>(), s["porosity_bulk"].dump(),
               s["coordination_number"].get<double>(), dir.string());
  }
  return result;
}

// The summary of the run in `dir` if it finished at the checkpoint's step
// (summary.json is written last, after the final checkpoint, so a summary
// whose step count matches the checkpoint's belongs to a finished run).
std::optional<nlohmann::json> finished_summary(const fs::path& dir,
                                               std::uint64_t checkpoint_steps) {
  std::ifstream in(dir / "summary.json");
  if (!in) return std::nullopt;
  nlohmann::json s = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!s.is_object() || !s.contains("steps") || !s["steps"].is_number_unsigned())
    return std::nullopt;
  if (s["steps"].get<std::uint64_t>() != checkpoint_steps) return std::nullopt;
  return s;
}

}  // namespace

RunResult run_case(const CaseConfig& config, const RunOptions& options) {
  return run_impl(config, options, nullptr);
}

RunResult resume_run(const fs::path& dir, const RunOptions& options) {
  std::string note;
  Checkpoint c;
  try {
    c = read_latest_checkpoint(dir, note);
  } catch (const CheckpointError& e) {
    throw ConfigError(fmt::format("cannot resume from '{}': {}", dir.string(), e.what()));
  }
  if (!note.empty() && !options.quiet) fmt::print(stderr, "finepack: warning: {}\n", note);
  if (std::optional<nlohmann::json> done = finished_summary(dir, c.state.steps)) {
    if (!options.quiet) {
      fmt::print(
          stderr,
          "finepack: the run in {} finished at step {}; nothing to resume, its outputs are kept\n",
          dir.string(), c.state.steps);
    }
    return {std::move(*done), dir, true};
  }
  const CaseConfig config = config_from_json(c.config_json, (dir / kCheckpointFile).string());
  fs::remove(dir / "summary.json");
  RunOptions o = options;
  o.out_dir = dir;
  return run_impl(config, o, &c);
}

}  // namespace finepack
