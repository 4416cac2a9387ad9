#include "run/run_case.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>

#include "analysis/coordination.hpp"
#include "config/config_error.hpp"
#include "config/load_case.hpp"
#include "config/param_table.hpp"
#include "files/atomic_file.hpp"
#include "insertion/particle_csv.hpp"
#include "output/vtu_writer.hpp"
#include "parallel/comm.hpp"
#include "run/checkpoint.hpp"
#include "run/run_loop.hpp"
#include "run/stop_signals.hpp"
#include "run/thread_policy.hpp"
#include "setup/case_setup.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

// The files that mark a folder as holding a run.
constexpr const char* kRunMarkers[] = {"summary.json", "energy.csv", "particles.pvd"};

// The process's peak resident memory so far (getrusage reports KiB on Linux).
std::size_t peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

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
  s["vdw_cutoff_m"] = sim.force_settings().reaches.cutoff;
  s["size_distribution"] = prep.size_description;
  s["threads"] = omp_get_max_threads();
  s["peak_memory_stepping_bytes"] = memory_stepping;
  s["vtu_snapshots"] = snapshots;
  s["config"] = config_to_json(config);
  s["units"] = {
      {"box_lengths", "m"},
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
      {"coordination_volume_weighted", "-"},
      {"coordination_by_species", "diameter_m in m; counts and neighbours per sphere -"},
      {"vdw_cutoff_m", "m"},
      {"processes",
       "exchange_s, wait_s in s; copy_bytes_per_step, resident_bytes, peak_memory_bytes in "
       "B; imbalance -"}};
  return s;
}

// This process's share of a run over several (mpirun), cut so that each
// column is at least the interaction range wide.
Simulation share_of_run(PreparedCase& prep, const Checkpoint* resume) {
  if (!prep.neighbor.sort_particles) {
    throw ConfigError(
        "neighbor.sort = false: a run over several processes orders its spheres by cell "
        "(the order that makes every process count give the same bits); drop the key, or run "
        "without mpirun");
  }
  const Particles& all = resume ? resume->state.particles : prep.particles;
  const Domain& domain = resume ? resume->domain : prep.domain;
  parallel::Layout layout;
  try {
    layout = parallel::choose_layout(
        parallel::size(), domain,
        Simulation::largest_range(all.max_radius(), prep.forces, prep.neighbor));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  if (resume) return Simulation(resume->state, domain, prep.forces, prep.neighbor, layout);
  return Simulation(std::move(prep.particles), domain, prep.forces, prep.neighbor, layout);
}

RunResult run_impl(const CaseConfig& config, const RunOptions& options, const Checkpoint* resume) {
  RunResult result;
  result.out_dir = options.out_dir.empty() ? fs::path(config.output.dir) : options.out_dir;
  const fs::path& dir = result.out_dir;
  const bool talk = !options.quiet && parallel::is_root();

  // Everything that can be wrong with the input fails here, before any
  // file is touched.
  PreparedCase prep = prepare_case(config);
  const std::size_t n = resume ? resume->state.particles.size() : prep.particles.size();
  use_threads(config, options.threads, n);
  if (!resume) {
    // The root makes the folder; its verdict is every process's.
    std::string refused;
    if (parallel::is_root()) {
      try {
        prepare_out_dir(dir, options.overwrite);
      } catch (const ConfigError& e) {
        refused = e.what();
      }
    }
    refused = parallel::from_root(refused);
    if (!refused.empty()) throw ConfigError(refused);
  }
  const bool several = parallel::started();  // mpirun, even with one process
  if (talk && several) {
    fmt::print(stderr, "finepack: {} processes x {} threads\n", parallel::size(),
               omp_get_max_threads());
  }
  // Collective: every process asks how many share its machine.
  const int here = parallel::size_on_this_machine();
  if (const std::string warning =
          oversubscription_warning(here, omp_get_max_threads(), machine_cores());
      !warning.empty() && !options.quiet && parallel::is_root()) {
    fmt::print(stderr, "finepack: warning: {}\n", warning);
  }
  if (talk) {
    fmt::print(stderr,
               "finepack: {} particles ({}), box {:.4g} x {:.4g} m, dt {:.4g} s, end {:.4g} s\n", n,
               prep.size_description, prep.domain.lx, prep.domain.ly, prep.forces.dt,
               config.run.end_time);
    if (config.laws.vdw)
      fmt::print(stderr, "finepack: vdW cut-off {:.4g} m\n", prep.forces.reaches.cutoff);
    if (resume)
      fmt::print(stderr, "finepack: resuming at step {} (t = {:.6g} s)\n", resume->state.steps,
                 static_cast<double>(resume->state.steps) * prep.forces.dt);
  }

  Simulation sim =
      several  ? share_of_run(prep, resume)
      : resume ? Simulation(resume->state, resume->domain, prep.forces, prep.neighbor)
               : Simulation(std::move(prep.particles), prep.domain, prep.forces, prep.neighbor);
  // From here to the summary, SIGINT and SIGTERM stop the run at the end
  // of a stretch, with a checkpoint.
  const StopSignals signals;
  RunLoop loop(config, prep, sim, {dir, talk && config.output.progress, {}}, resume);
  const std::uint64_t stop_after = options.stop_after_steps;
  RunLoop::Hooks hooks;
  hooks.stop = [stop_after](std::uint64_t s) {
    // A signal may reach one process first: it stops them all.
    return parallel::any_of(StopSignals::requested()) || (stop_after && s == stop_after);
  };
  const std::uint64_t target =
      stop_after > sim.steps() ? std::min(stop_after, loop.total_steps()) : loop.total_steps();
  if (loop.step_until(target, true, hooks) == RunLoop::End::kStopped) {
    throw RunInterrupted(
        fmt::format("stopped at step {} (t = {:.6g} s); the state is saved: continue "
                    "with `finepack run --resume {}`",
                    sim.steps(), sim.time(), dir.string()));
  }
  result.summary = write_final_outputs(config, prep, sim, loop, resume != nullptr, dir);
  const nlohmann::json& s = result.summary;
  if (talk) {
    fmt::print(stderr,
               "finepack: {} steps, t = {:.4g} s{}, {:.1f} s wall, {:.3g} particle-steps/s\n",
               sim.steps(), sim.time(), loop.settled() ? " (settled)" : "", loop.wall_time(),
               s["particle_steps_per_s"].get<double>());
    // The bulk porosity is null when the bed is too thin for its slab.
    const nlohmann::json& bulk = s["porosity_bulk"];
    fmt::print(stderr, "finepack: porosity {:.4f}, bulk {}, coordination {:.3f}; outputs in {}\n",
               s["porosity"].get<double>(),
               bulk.is_number() ? fmt::format("{:.4f}", bulk.get<double>()) : "- (bed too thin)",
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

// The process's resident memory now (/proc/self/statm, in pages).
std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

// What each process of a run over several cost (on the root; null
// elsewhere): its particles, its copies of its neighbours', the wall time
// it spent exchanging them and waiting for the others, and the imbalance,
// the slowest process's work (stepping less exchange and waiting) over the
// mean. Collective.
nlohmann::json share_costs(const parallel::Partition& share, double wall) {
  parallel::ShareCost mine = share.cost();
  mine.resident_bytes = resident_bytes();
  mine.peak_bytes = peak_resident_bytes();
  const parallel::Packets all =
      parallel::gather_to_root(std::span(reinterpret_cast<const std::byte*>(&mine), sizeof mine));
  if (!parallel::is_root()) return nullptr;
  nlohmann::json per = nlohmann::json::array();
  double work_max = 0.0, work_sum = 0.0;
  for (const auto& packet : all) {
    parallel::ShareCost c;
    std::memcpy(&c, packet.data(), sizeof c);
    const double work = std::max(0.0, wall - c.exchange_s - c.wait_s);
    work_max = std::max(work_max, work);
    work_sum += work;
    per.push_back({{"particles", c.owned},
                   {"copies", c.copies},
                   {"exchange_s", c.exchange_s},
                   {"wait_s", c.wait_s},
                   {"copy_bytes_per_step", c.bytes_per_step},
                   {"resident_bytes", c.resident_bytes},
                   {"peak_memory_bytes", c.peak_bytes}});
  }
  const double mean = work_sum / static_cast<double>(all.size());
  return {{"count", all.size()},
          {"layout", {share.layout().px, share.layout().py}},
          {"imbalance", mean > 0.0 ? work_max / mean : 1.0},
          {"per_process", per}};
}

// The end-of-run files of a whole run's state (the root's, in a run over
// several processes).
nlohmann::json write_final_files(const CaseConfig& config, const PreparedCase& prep,
                                 Simulation& sim, const Energy& e, const RunLoop& loop,
                                 bool resumed, const fs::path& dir, std::size_t memory_stepping,
                                 const nlohmann::json& processes = {}) {
  if (!loop.is_folder(dir)) {  // the final state alone
    PvdSeries(dir, snapshot_format(config))
        .write(sim.time(), sim.particles(), coordination_numbers(sim.particles(), sim.domain()));
  }
  write_particle_csv(dir / "particles.csv", sim.particles(), material_names(config));
  const PairSource pairs = [&sim](const PairVisitor& visit) { sim.for_each_pair(visit); };

  nlohmann::json s;
  s["name"] = config.name;
  s["n_particles"] = sim.particles().size();
  s["box_lengths"] = {sim.domain().lx, sim.domain().ly};
  s.update(analyze_state(sim.particles(), sim.domain(), &pairs, config, dir));
  s.update(run_summary(config, prep, sim, e, loop.wall_time(), loop.settled(), resumed,
                       memory_stepping, loop.snapshots()));
  if (!processes.is_null()) s["processes"] = processes;
  write_file_atomically(dir / "summary.json", s.dump(2) + "\n");
  return s;
}

}  // namespace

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

nlohmann::json write_final_outputs(const CaseConfig& config, const PreparedCase& prep,
                                   Simulation& sim, RunLoop& loop, bool resumed,
                                   const fs::path& dir) {
  const std::size_t memory_stepping = peak_resident_bytes();  // before the outputs add theirs
  // The processes' costs of the stepping, before the outputs' gathers.
  const nlohmann::json processes =
      sim.partition() ? share_costs(*sim.partition(), loop.wall_time()) : nlohmann::json();
  sim.release_stepping_scratch();  // the final files' memory comes from it
  const Energy e = sim.energy();
  if (parallel::is_root()) fs::create_directories(dir);
  if (loop.is_folder(dir)) loop.finish(e);
  if (!sim.partition())
    return write_final_files(config, prep, sim, e, loop, resumed, dir, memory_stepping);
  // A share: the whole state on the root writes the files; every process
  // returns the root's summary.
  std::optional<Simulation> whole = sim.gather();
  nlohmann::json s;
  if (whole) {
    s = write_final_files(config, prep, *whole, e, loop, resumed, dir, memory_stepping, processes);
  }
  return nlohmann::json::parse(parallel::from_root(s.dump()));
}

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
