#include "run/run_case.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <mutex>
#include <optional>

#include <fmt/format.h>
#include <fmt/os.h>

#include "analysis/coordination.hpp"
#include "analysis/force_distribution.hpp"
#include "analysis/porosity.hpp"
#include "analysis/rdf.hpp"
#include "config/config_error.hpp"
#include "config/load_case.hpp"
#include "config/param_table.hpp"
#include "setup/case_setup.hpp"
#include "insertion/particle_csv.hpp"
#include "files/atomic_file.hpp"
#include "run/checkpoint.hpp"
#include "output/result_files.hpp"
#include "output/vtu_writer.hpp"
#include "run/health_check.hpp"
#include "run/progress.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

// The files that mark a folder as holding a run.
constexpr const char* kRunMarkers[] = {"summary.json", "energy.csv", "particles.pvd"};

void prepare_out_dir(const fs::path& dir, bool overwrite) {
  for (const char* m : kRunMarkers) {
    if (fs::exists(dir / m) && !overwrite) {
      throw ConfigError(fmt::format("output folder '{}' already holds a run ({}); choose another "
                                    "with --out or pass --overwrite",
                                    dir.string(), m));
    }
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError(fmt::format("cannot create output folder '{}': {}", dir.string(), ec.message()));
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

class EnergyLog {
 public:
  EnergyLog(const fs::path& file, bool append) : out_(file, append ? std::ios::app : std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot write " + file.string());
    if (!append) out_ << "t_s,ke_translational_J,ke_rotational_J,pe_gravity_J,contacts,floor_contacts,max_speed_m_per_s\n";
  }
  void write(double t, const Energy& e, const ForceStats& s) {
    out_ << fmt::format("{},{},{},{},{},{},{}\n", t, e.kinetic_translational, e.kinetic_rotational,
                        e.potential_gravity, s.contacts, s.floor_contacts, e.max_speed);
    out_.flush();
    if (!out_) throw std::runtime_error("cannot write energy.csv (disk full?)");
  }

 private:
  std::ofstream out_;
};

class TraceLog {
 public:
  TraceLog(const fs::path& file, bool append) : out_(file, append ? std::ios::app : std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot write " + file.string());
    if (!append) out_ << "step,t_s,id,radius_m,x_m,y_m,z_m,vx_m_per_s,vy_m_per_s,vz_m_per_s,wx_rad_per_s,wy_rad_per_s,wz_rad_per_s\n";
  }
  void write(std::uint64_t step, double t, const Particles& p) {
    std::vector<std::size_t> slot(p.size());
    for (std::size_t s = 0; s < p.size(); ++s) slot[p.tag[s]] = s;
    for (std::size_t s : slot) {
      out_ << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", step, t, p.user_id[s], p.radius[s],
                          p.position[s].x, p.position[s].y, p.position[s].z, p.velocity[s].x,
                          p.velocity[s].y, p.velocity[s].z, p.omega[s].x, p.omega[s].y, p.omega[s].z);
    }
  }

 private:
  std::ofstream out_;
};

// docs/PHYSICS.md section 7 [choice]: at rest once the kinetic energy is below a
// small fraction of the potential energy released, at two checks in a row.
class RestCriterion {
 public:
  RestCriterion(const RunConfig& run, double pe_initial, int hits)
      : run_(run), pe0_(pe_initial), hits_(hits) {}
  [[nodiscard]] int hits() const { return hits_; }
  bool check(double t, const Energy& e) {
    const double released = pe0_ - e.potential_gravity;
    const bool quiet = released > 0.0 && e.kinetic() < run_.settle_ke_fraction * released;
    hits_ = quiet ? hits_ + 1 : 0;
    return run_.settle && t >= run_.settle_min_time && hits_ >= 2;
  }

 private:
  const RunConfig& run_;
  double pe0_;
  int hits_;
};

}  // namespace

nlohmann::json analyze_state(const Particles& p, const Domain& domain, const PairSource* pairs,
                             const CaseConfig& config, const fs::path& out_dir) {
  nlohmann::json s;
  const std::vector<int> z = coordination_numbers(p, domain);
  const CoordinationHistogram hist = coordination_histogram(z);
  write_coordination_csv(out_dir / "coordination.csv", hist);
  s["coordination_number"] = mean_coordination(z);

  const Porosity por = porosity(p, domain, config.output.bulk_margin);
  s["porosity"] = por.box;
  s["porosity_bulk"] = por.bulk_valid ? nlohmann::json(por.bulk) : nlohmann::json(nullptr);
  s["packing_height_m"] = por.h_top;
  s["bulk_slab_m"] = {por.slab_lo, por.slab_hi};

  const double unit = rdf_length_unit(p);
  const double half_box = 0.499 * std::min(domain.lx, domain.ly) / unit;
  const Rdf rdf = radial_distribution(p, domain, unit, std::min(config.output.rdf_max, half_box),
                                      config.output.rdf_bin);
  write_rdf_csv(out_dir / "rdf.csv", rdf);
  s["rdf_length_unit_m"] = unit;

  if (pairs) {
    // Two passes over the pairs (each a force evaluation of the state): the
    // first counts them and surveys the force samples, the second bins the
    // samples and writes contacts.csv. No table of records or samples is
    // held: at a million spheres it would set the run's memory peak.
    const double g = config.laws.gravity ? config.domain.gravity : 0.0;
    std::optional<ForceDistributionBuilder> forces;
    if (g > 0.0) {
      ForceHistogramOptions opt;
      opt.bins = static_cast<std::size_t>(config.output.force_bins);
      forces.emplace(p, g, opt);
    }
    std::size_t records = 0;
    (*pairs)([&](const PairRecord& r) {
      ++records;
      if (forces) forces->survey(r);
    });
    if (records > 0) {
      if (forces) forces->end_survey();
      ContactsCsvWriter contacts(out_dir / "contacts.csv", p);
      (*pairs)([&](const PairRecord& r) {
        if (forces) forces->bin(r);
        contacts.write(r);
      });
      contacts.commit();
      if (forces) {
        const ForceDistributions f = forces->finish();
        write_forces_csv(out_dir / "forces.csv", f);
        s["z_c_mean_per_contact"] = f.contact_zc.mean;
        s["z_v_mean_per_contact"] = f.contact_zv.mean;
      }
    }
  }
  return s;
}

namespace {

// Set by SIGINT/SIGTERM; the loop checkpoints and stops at the next step.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// Installs the handlers while at least one run is active (a study may run
// several at once): the first installs them, the last restores the old ones.
class SignalGuard {
 public:
  SignalGuard() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (active_++ == 0) {
      g_stop_signal = 0;
      old_int_ = std::signal(SIGINT, on_stop_signal);
      old_term_ = std::signal(SIGTERM, on_stop_signal);
    }
  }
  ~SignalGuard() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (--active_ == 0) {
      std::signal(SIGINT, old_int_);
      std::signal(SIGTERM, old_term_);
    }
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  static inline std::mutex mutex_;
  static inline int active_ = 0;
  static inline void (*old_int_)(int) = SIG_DFL;
  static inline void (*old_term_)(int) = SIG_DFL;
};

// Keeps the rows of a CSV log whose first (step or time) column is at most
// `last`: a resumed run rewrites what came after its checkpoint.
void truncate_log(const fs::path& file, double last, int column) {
  std::ifstream in(file);
  if (!in) return;
  std::string line, kept;
  std::getline(in, line);
  kept = line + "\n";
  while (std::getline(in, line)) {
    std::size_t pos = 0;
    for (int c = 0; c < column; ++c) pos = line.find(',', pos) + 1;
    if (std::stod(line.substr(pos)) <= last * (1.0 + 1e-12)) kept += line + "\n";
  }
  in.close();
  write_file_atomically(file, kept);
}

std::uint64_t steps_for(double interval, double dt) {
  return interval > 0.0 ? every(interval, dt) : 0;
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
  int threads = options.threads > 0 ? options.threads : config.run.threads;
  // Automatic: below a few thousand spheres a step is too short for the
  // threads' start-up and barriers to pay off.
  constexpr std::size_t kParticlesPerThread = 2000;
  if (threads == 0 && n < kParticlesPerThread) threads = 1;
  if (threads > 0) omp_set_num_threads(threads);
  if (!resume) prepare_out_dir(dir, options.overwrite);
  if (talk) {
    fmt::print(stderr, "finepack: {} particles ({}), box {:.4g} x {:.4g} m, dt {:.4g} s, end {:.4g} s\n",
               n, prep.size_description, prep.domain.lx, prep.domain.ly, prep.forces.dt,
               config.run.end_time);
    if (config.laws.vdw) fmt::print(stderr, "finepack: vdW cut-off {:.4g} m\n", prep.forces.material.vdw_cutoff);
  }

  Simulation sim = resume ? Simulation(resume->state, resume->domain, prep.forces, prep.neighbor)
                          : Simulation(std::move(prep.particles), prep.domain, prep.forces, prep.neighbor);
  const double dt = sim.dt();
  const auto total_steps = static_cast<std::uint64_t>(std::ceil(config.run.end_time / dt - 1e-9));
  const std::uint64_t energy_every = every(config.output.energy_interval, dt);
  const std::uint64_t settle_every = every(config.run.settle_check_interval, dt);
  const std::uint64_t vtu_every = steps_for(config.output.vtu_interval, dt);
  const std::uint64_t checkpoint_every = steps_for(config.run.checkpoint_interval, dt);
  const auto trace_every = static_cast<std::uint64_t>(config.output.trace_every);

  if (resume) {
    truncate_log(dir / "energy.csv", sim.time(), 0);
    if (trace_every > 0) truncate_log(dir / "trace.csv", static_cast<double>(sim.steps()), 0);
    if (talk) fmt::print(stderr, "finepack: resuming at step {} (t = {:.6g} s)\n", sim.steps(), sim.time());
  }
  EnergyLog energy_log(dir / "energy.csv", resume != nullptr);
  std::optional<TraceLog> trace;
  if (trace_every > 0) trace.emplace(dir / "trace.csv", resume != nullptr);
  PvdSeries vtu(dir);
  if (resume) vtu.restore(resume->run.vtu_times, resume->run.vtu_files);
  auto snapshot = [&] { vtu.write(sim.time(), sim.particles(), coordination_numbers(sim.particles(), sim.domain())); };

  Energy e = sim.energy();
  const double pe_initial = resume ? resume->run.pe_initial : e.potential_gravity;
  RestCriterion rest(config.run, pe_initial, resume ? resume->run.rest_hits : 0);
  if (!resume) {
    energy_log.write(0.0, e, sim.last_stats());
    snapshot();
    if (trace) trace->write(0, 0.0, sim.particles());
  }

  Progress progress(talk && config.output.progress, config.run.end_time);
  HealthLimits health{config.run.max_overlap_fraction, 10.0 * prep.time_step.impact_speed, dt,
                      prep.time_step.safe_dt};
  const double wall_before = resume ? resume->run.wall_time : 0.0;
  const auto wall_start = std::chrono::steady_clock::now();
  auto wall_elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  auto save = [&] {
    const std::string config_json = config_to_json(config).dump();
    const RunBookkeeping run{pe_initial, rest.hits(), wall_before + wall_elapsed(), vtu.times(), vtu.files()};
    write_checkpoint(dir, {config_json, sim.domain(), sim.saved_view(), run});
  };
  double last_wall_checkpoint = 0.0;
  // On a numerical failure: keep the last state for inspection, say why,
  // and write no summary (the run did not finish). The last good checkpoint
  // stays as it was.
  auto fail = [&](const std::string& why) {
    progress.finish();
    write_particle_csv(dir / "failed_state.csv", sim.particles());
    nlohmann::json f{{"error", why}, {"step", sim.steps()}, {"time_s", sim.time()}};
    write_file_atomically(dir / "failure.json", f.dump(2) + "\n");
    throw NumericalFailure(why + fmt::format("\n(last state in {})", (dir / "failed_state.csv").string()));
  };

  SignalGuard signals;
  bool settled = false;
  // Steps run in stretches that end where anything reads the state (an
  // output, a check, a checkpoint, a look at the signals): inside a stretch
  // the steps are fused (Simulation::advance), with the same results.
  // Stretches stay short enough (about kStretchParticleSteps of work) for a
  // signal or the wall-clock checkpoint to be seen within a second or so.
  constexpr std::uint64_t kStretchParticleSteps = 10'000'000;
  const std::uint64_t stretch_cap = std::max<std::uint64_t>(1, kStretchParticleSteps / std::max<std::size_t>(n, 1));
  auto next_multiple = [](std::uint64_t s, std::uint64_t every) { return (s / every + 1) * every; };
  while (sim.steps() < total_steps) {
    const std::uint64_t from = sim.steps();
    std::uint64_t until = std::min({total_steps, from + stretch_cap, next_multiple(from, 1000)});
    for (const std::uint64_t every : {energy_every, settle_every, vtu_every, checkpoint_every, trace_every}) {
      if (every > 0) until = std::min(until, next_multiple(from, every));
    }
    if (options.stop_after_steps > from) until = std::min<std::uint64_t>(until, options.stop_after_steps);
    sim.advance(until - from, config.run.max_overlap_fraction);
    const std::uint64_t s = sim.steps();
    const bool energy_due = s % energy_every == 0;
    const bool settle_due = s % settle_every == 0;
    if (auto bad = check_overlap(sim, health)) fail(*bad);
    if (energy_due || settle_due) {
      e = sim.energy();
      if (auto bad = check_state(sim, e, health)) fail(*bad);
    }
    if (energy_due) energy_log.write(sim.time(), e, sim.last_stats());
    if (trace && s % trace_every == 0) trace->write(s, sim.time(), sim.particles());
    if (vtu_every && s % vtu_every == 0 && s < total_steps) snapshot();
    progress.update(sim.time(), s, e.kinetic(), sim.last_stats().contacts);
    if (settle_due && rest.check(sim.time(), e)) {
      settled = true;
      break;
    }
    const bool stop = g_stop_signal != 0 || (options.stop_after_steps && s == options.stop_after_steps);
    const bool wall_due = config.run.checkpoint_wall_interval > 0.0 && s % 1000 == 0 &&
                          wall_elapsed() - last_wall_checkpoint > config.run.checkpoint_wall_interval;
    if (stop || wall_due || (checkpoint_every && s % checkpoint_every == 0)) {
      save();
      if (wall_due) last_wall_checkpoint = wall_elapsed();
    }
    if (stop) {
      progress.finish();
      throw RunInterrupted(fmt::format("stopped at step {} (t = {:.6g} s); the state is saved: continue "
                                       "with `finepack run --resume {}`",
                                       s, sim.time(), dir.string()));
    }
  }
  const double wall = wall_before + wall_elapsed();
  const std::size_t memory_stepping = peak_resident_bytes();  // before the outputs add theirs
  progress.finish();
  sim.release_stepping_scratch();  // the final files' memory comes from it

  e = sim.energy();
  if (sim.steps() % energy_every != 0) energy_log.write(sim.time(), e, sim.last_stats());
  snapshot();
  save();  // the final state can be continued too (a longer end_time)
  write_particle_csv(dir / "particles.csv", sim.particles());
  const PairSource pairs = [&sim](const PairVisitor& visit) { sim.for_each_pair(visit); };

  nlohmann::json& s = result.summary;
  s["name"] = config.name;
  s["n_particles"] = sim.particles().size();
  s["box_lengths"] = {sim.domain().lx, sim.domain().ly};
  s.update(analyze_state(sim.particles(), sim.domain(), &pairs, config, dir));
  s["steps"] = sim.steps();
  s["dt"] = dt;
  s["safe_dt"] = prep.time_step.safe_dt;
  s["simulated_time"] = sim.time();
  s["wall_time_s"] = wall;
  s["particle_steps_per_s"] = wall > 0.0 ? static_cast<double>(sim.particles().size()) * sim.steps() / wall : 0.0;
  s["kinetic_energy"] = e.kinetic();
  s["settled"] = settled;
  s["resumed"] = resume != nullptr;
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
  s["vtu_snapshots"] = vtu.count();
  s["config"] = config_to_json(config);
  s["units"] = {{"box_lengths", "m"}, {"dt", "s"}, {"simulated_time", "s"}, {"wall_time_s", "s"},
                {"kinetic_energy", "J"}, {"particle_steps_per_s", "1/s"}, {"porosity", "-"},
                {"peak_memory_stepping_bytes", "B"},
                {"coordination_number", "-"}, {"vdw_cutoff_m", "m"}};
  write_file_atomically(dir / "summary.json", s.dump(2) + "\n");
  if (talk) {
    fmt::print(stderr, "finepack: {} steps, t = {:.4g} s{}, {:.1f} s wall, {:.3g} particle-steps/s\n",
               sim.steps(), sim.time(), settled ? " (settled)" : "", wall,
               s["particle_steps_per_s"].get<double>());
    fmt::print(stderr, "finepack: porosity {:.4f}, bulk {}, coordination {:.3f}; outputs in {}\n",
               s["porosity"].get<double>(), s["porosity_bulk"].dump(), s["coordination_number"].get<double>(),
               dir.string());
  }
  return result;
}

}  // namespace

RunResult run_case(const CaseConfig& config, const RunOptions& options) {
  return run_impl(config, options, nullptr);
}

namespace {

// The summary of the run in `dir` if it finished at the checkpoint's step
// (summary.json is written last, after the final checkpoint, so a summary
// whose step count matches the checkpoint's belongs to a finished run).
std::optional<nlohmann::json> finished_summary(const fs::path& dir, std::uint64_t checkpoint_steps) {
  std::ifstream in(dir / "summary.json");
  if (!in) return std::nullopt;
  nlohmann::json s = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!s.is_object() || !s.contains("steps") || !s["steps"].is_number_unsigned()) return std::nullopt;
  if (s["steps"].get<std::uint64_t>() != checkpoint_steps) return std::nullopt;
  return s;
}

}  // namespace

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
      fmt::print(stderr, "finepack: the run in {} finished at step {}; nothing to resume, its outputs are kept\n",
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
