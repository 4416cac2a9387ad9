#include "study/study_runner.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <thread>

#include "config/config_error.hpp"
#include "config/param_table.hpp"
#include "files/json_file.hpp"
#include "run/checkpoint.hpp"
#include "run/run_case.hpp"
#include "setup/case_setup.hpp"
#include "study/case_over_processes.hpp"
#include "study/study_manifest.hpp"
#include "study/study_progress.hpp"
#include "study/study_table.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct PlannedCase {
  std::string name;
  CaseConfig config;
  std::vector<Override> overrides;  // over the study's base file, making `config`
  double cost = 0.0;  // particle-steps up to end_time: an upper bound, runs stop once at rest
  bool finished = false;
  bool selected = true;
};

PlannedCase plan(const Study& study, const StudyCase& c, const StudyOptions& options) {
  PlannedCase p{c.name, resolve_study_case(study, c, options.extra),
                study_case_overrides(c, options.extra)};
  try {
    const PreparedCase prep =
        prepare_case(p.config);  // sizes, lattice, safe dt: fails before any run
    p.cost = static_cast<double>(prep.particles.size()) *
             std::ceil(p.config.run.end_time / prep.forces.dt);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("study '{}', case '{}': {}", study.name, c.name, e.what()));
  }
  const fs::path summary = options.out_dir / c.name / "summary.json";
  if (!fs::exists(summary)) return p;
  const std::optional<json> stored = read_json_file(summary);
  if (!stored || !stored->contains("config")) {
    fmt::print(stderr, "study: {} is unreadable; case {} runs again\n", summary.string(), c.name);
    return p;
  }
  const std::string diff = config_difference((*stored)["config"], config_to_json(p.config));
  if (!diff.empty()) {
    throw ConfigError(
        fmt::format("case '{}' in '{}' was run with another configuration ({}); run this "
                    "study into another folder with --out, or delete that case folder",
                    c.name, options.out_dir.string(), diff));
  }
  p.finished = true;
  return p;
}

// True when `partial` holds a checkpoint of this very case, so that an
// interrupted run can continue instead of starting over.
bool can_continue(const PlannedCase& p, const fs::path& partial) {
  if (!fs::exists(partial / kCheckpointFile) && !fs::exists(partial / kPreviousCheckpointFile))
    return false;
  try {
    std::string note;
    const Checkpoint c = read_latest_checkpoint(partial, note);
    return config_difference(json::parse(c.config_json), config_to_json(p.config)).empty();
  } catch (const std::exception&) {
    return false;  // unreadable: start over
  }
}

// The case run in this process, or over processes when `launch` is given
// (its overrides, folder and resume filled in here); its summary.
json run_case_here_or_over(const PlannedCase& p, const fs::path& dir, bool resume,
                           const RunOptions& base, std::optional<CaseLaunch> launch) {
  if (launch) {
    launch->overrides = p.overrides;
    launch->out_dir = dir;
    launch->resume = resume;
    json summary = run_case_over_processes(*launch);
    // The case file and overrides travelled as text: the run must be the
    // case the study planned.
    const std::string diff =
        config_difference(summary.value("config", json::object()), config_to_json(p.config));
    if (!diff.empty())
      throw std::runtime_error("the run under mpirun was not the planned case: " + diff);
    return summary;
  }
  RunOptions o = base;
  o.out_dir = dir;
  o.overwrite = true;
  return (resume ? resume_run(dir, o) : run_case(p.config, o)).summary;
}

// Runs one case into <name>.partial (continuing its checkpoint when an
// earlier invocation was interrupted), then renames it into place.
json run_into_place(const PlannedCase& p, const fs::path& study_dir, const RunOptions& base,
                    const std::optional<CaseLaunch>& launch) {
  const fs::path final_dir = study_dir / p.name;
  const fs::path partial = study_dir / (p.name + ".partial");
  const bool resume = can_continue(p, partial);
  if (resume) {
    if (!base.quiet) fmt::print(stderr, "study: {} continues from its checkpoint\n", p.name);
  } else {
    fs::remove_all(partial);  // nothing to continue from
  }
  json summary = run_case_here_or_over(p, partial, resume, base, launch);
  fs::remove_all(final_dir);  // a folder without summary.json holds no finished run
  fs::rename(partial, final_dir);
  return summary;
}

}  // namespace

std::string config_difference(const json& stored, const json& wanted) {
  static const std::set<std::string> kIgnored{"run.threads", "output.progress", "output.dir",
                                              "run.checkpoint_interval",
                                              "run.checkpoint_wall_interval"};
  for (const auto& [key, value] : wanted.items()) {
    if (kIgnored.count(key) || !stored.contains(key)) continue;
    if (stored[key] != value)
      return fmt::format("{}: {} there, {} in the study", key, stored[key].dump(), value.dump());
  }
  return "";
}

StudyReport run_study(const Study& study, const StudyOptions& options) {
  check_case_names(study);
  if (options.processes > 1) check_mpirun_usable();
  const Study selection = select_cases(study, options.only);
  std::set<std::string> selected;
  for (const StudyCase& c : selection.cases) selected.insert(c.name);

  std::vector<PlannedCase> cases;
  for (const StudyCase& c : study.cases) {
    cases.push_back(plan(study, c, options));
    cases.back().selected = selected.count(c.name) > 0;
  }

  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec)
    throw ConfigError(
        fmt::format("cannot create study folder '{}': {}", options.out_dir.string(), ec.message()));
  write_study_manifest(options.out_dir, study, options.extra);
  write_study_table(options.out_dir, study);

  StudyReport report;
  std::vector<const PlannedCase*> queue;
  double pending_cost = 0.0;
  for (const PlannedCase& p : cases) {
    if (!p.selected) continue;
    ++report.total;
    if (p.finished) {
      ++report.skipped;
      continue;
    }
    queue.push_back(&p);
    pending_cost += p.cost;
  }
  const int jobs = std::max(
      1, std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(1, queue.size()))));
  RunOptions run_options;
  run_options.threads = options.threads > 0 ? options.threads : (options.jobs > 1 ? 1 : 0);
  // One case at a time may show its own progress line; several would garble it.
  run_options.quiet = options.quiet || jobs > 1;
  run_options.stop_after_steps = options.stop_after_steps;
  std::optional<CaseLaunch> launch;
  if (options.processes > 1) {
    launch.emplace();
    launch->processes = options.processes;
    launch->share_cores = jobs > 1;
    // One thread a process unless told: the processes share the cores.
    launch->threads = options.threads > 0 ? options.threads : 1;
    launch->quiet = run_options.quiet;
    launch->base_file = study.base_file;
  }
  StudyProgress progress(report.total, report.skipped, pending_cost, jobs, options.quiet);
  progress.opening(study.name, options.out_dir.string(), queue.size(),
                   launch ? launch->threads : run_options.threads, options.processes);
  std::mutex mutex;  // guards report and the table
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stopping{false};  // Ctrl-C: start no further case
  auto worker = [&] {
    for (std::size_t k = next++; k < queue.size() && !stopping; k = next++) {
      const PlannedCase& p = *queue[k];
      progress.started(p.name, report.skipped + k);
      const auto t0 = std::chrono::steady_clock::now();
      try {
        const json summary = run_into_place(p, options.out_dir, run_options, launch);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard lock(mutex);
        ++report.ran;
        write_study_table(options.out_dir, study);
        progress.finished(p.name, p.cost, wall, summary);
      } catch (const RunInterrupted&) {
        // The case saved a checkpoint in its .partial folder; the next
        // invocation continues it.
        stopping = true;
        std::lock_guard lock(mutex);
        report.interrupted = true;
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex);
        report.failed.push_back(p.name);
        progress.failed(p.name, p.cost, e.what());
      }
    }
  };
  if (jobs == 1) {
    worker();  // on this thread, so that a multi-threaded case keeps its OpenMP team
  } else {
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  progress.closing(study.name, report.ran, report.failed.size(), report.interrupted,
                   (options.out_dir / "study_table.md").string());
  return report;
}

}  // namespace finepack
