#include "run/open_run.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <stdexcept>

#include "config/config_error.hpp"
#include "config/live_edit.hpp"
#include "config/load_case.hpp"
#include "parallel/comm.hpp"
#include "parallel/partition.hpp"
#include "run/run_folder.hpp"
#include "run/thread_policy.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

// The cut of the run over this job's processes (the whole run for one),
// each column at least the interaction range wide.
parallel::Layout layout_of(const PreparedCase& prep, const Particles& all, const Domain& domain) {
  if (parallel::size() == 1) return {};
  if (!prep.neighbor.sort_particles) {
    throw ConfigError(
        "neighbor.sort = false: a run over several processes orders its spheres by cell "
        "(the order that makes every process count give the same bits); drop the key, or run "
        "without mpirun");
  }
  try {
    return parallel::choose_layout(parallel::size(), domain,
                                   Simulation::largest_range(std::max(all.max_radius(), prep.r_max),
                                                             prep.forces, prep.neighbor));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
}

}  // namespace

OpenRun open_case(const CaseConfig& config, int threads) {
  OpenRun run;
  run.config = config;
  run.prep = prepare_case(run.config);
  // Each [[events]] entry's settings, resolved now: a mistake in one is
  // found before the run starts.
  CaseConfig edited = run.config;
  ForceSettings forces = run.prep.forces;
  for (const EventEntry& e : run.config.events) {
    edited = edited_config(edited, event_overrides(e));
    forces = live_forces(edited, run.prep, forces);
  }
  use_threads(run.config, threads,
              run.prep.particles.size() + (run.prep.pour ? run.prep.pour->radius.size() : 0));
  const parallel::Layout layout = layout_of(run.prep, run.prep.particles, run.prep.domain);
  run.sim =
      std::make_unique<Simulation>(std::move(run.prep.particles), run.prep.domain, run.prep.forces,
                                   run.prep.neighbor, layout, run.prep.r_max);
  return run;
}

Reopened open_checkpoint(const fs::path& dir, int threads) {
  Reopened out;
  Checkpoint c = read_latest_checkpoint(dir, out.note);
  out.steps = c.state.steps;
  if ((out.finished = finished_summary(dir, c.state.steps))) return out;
  OpenRun run;
  run.config = config_from_json(c.config_json, (dir / kCheckpointFile).string());
  run.prep = prepare_case(run.config);
  // The time step the run began with, kept through its live edits (an
  // automatic one of the edited case may differ).
  if (c.state.dt > 0.0) run.prep.forces.dt = c.state.dt;
  use_threads(run.config, threads, c.state.particles.size());
  const parallel::Layout layout = layout_of(run.prep, c.state.particles, c.domain);
  run.sim =
      std::make_unique<Simulation>(c.state, c.domain, run.prep.forces, run.prep.neighbor, layout);
  run.resumed = std::move(c);
  out.run = std::move(run);
  return out;
}

}  // namespace finepack
