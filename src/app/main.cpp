// finepack command line: run | info | analyze | params.
#include <fmt/format.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "config/config_error.hpp"
#include "core/build_info.hpp"
#include "parallel/comm.hpp"
#include "run/health_check.hpp"
#include "run/run_case.hpp"

namespace {

// A failure's message and status. In a run over several processes the
// others may be waiting for this one: the whole job ends.
int failed(const std::string& what, int status) {
  if (finepack::parallel::size() > 1) finepack::parallel::abort_all(what, status);
  fmt::print(stderr, "finepack: {}\n", what);
  return status;
}

// Large blocks straight from the kernel and back to it when freed. glibc
// otherwise raises its threshold to the largest block freed so far, and
// later blocks of tens of MB (a rebuild's buffers, the energy sums'
// packets, a gather's) come from the heap, where they stay resident once
// freed: on 2 processes a 1,012,500-sphere bed held 11 % more at the end of
// its stepping that way, and one process 4 % more at its peak.
void return_large_blocks() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  using namespace finepack;
  return_large_blocks();
  parallel::start_if_launched(argc, argv);
  CLI::App app{"finepack: DEM packing of fine cohesive powders (Jia et al., Powder Technol. 2012)"};
  app.set_version_flag("--version", "finepack " + build_description());
  app.require_subcommand(1);

  RunArgs run;
  CLI::App* run_cmd =
      app.add_subcommand("run", "run a case (default: the paper's monosized 50 um case)");
  run_cmd->add_option("case", run.case_file, "case file (TOML)")->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out_dir, "output folder (default: output.dir of the case)");
  run_cmd
      ->add_option("--set", run.overrides,
                   "override a config key, e.g. --set particles.diameter=1e-4")
      ->take_all();
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (results do not depend on it)")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_flag("--quiet", run.quiet, "no progress line or messages");
  run_cmd->add_flag("--overwrite", run.overwrite, "replace a run already in the output folder");
  run_cmd
      ->add_option("--resume", run.resume_dir,
                   "continue the run in this folder from its checkpoint")
      ->check(CLI::ExistingDirectory)
      ->excludes("case");

  InfoArgs info;
  CLI::App* info_cmd = app.add_subcommand("info", "print the derived quantities of a case");
  info_cmd->add_option("case", info.case_file, "case file (TOML)")->check(CLI::ExistingFile);
  info_cmd->add_option("--set", info.overrides, "override a config key")->take_all();

  AnalyzeArgs analyze;
  CLI::App* analyze_cmd =
      app.add_subcommand("analyze", "recompute the measurements of a saved state");
  analyze_cmd->add_option("particles", analyze.particles_file, "particles.csv of a run")
      ->required()
      ->check(CLI::ExistingFile);
  analyze_cmd->add_option("--case", analyze.case_file,
                          "case file (default: summary.json beside the CSV)");
  analyze_cmd->add_option("--box", analyze.box, "periodic lengths lx ly (m)")->expected(2);
  analyze_cmd->add_option("--out", analyze.out_dir,
                          "output folder (default: beside the CSV, analysis/)");

  CLI::App* params_cmd = app.add_subcommand("params", "list every config key (markdown)");

  // Subcommands that register themselves, each in its own file; they set
  // `status` from their callback.
  int status = 0;
  add_verify_command(app, status);
  add_study_commands(app, status);

  // One place turns every failure into its message and exit status; the
  // study and verify callbacks run inside parse().
  try {
    app.parse(argc, argv);
    if (*run_cmd) return command_run(run);
    if (*info_cmd) return command_info(info);
    if (*analyze_cmd) return command_analyze(analyze);
    if (*params_cmd) return command_params();
    return status;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e) == 0 ? 0 : 2;  // usage errors: status 2, like bad input
    if (code != 0 && parallel::size() > 1) parallel::abort_all("bad command line", code);
    return code;
  } catch (const ConfigError& e) {
    return failed(fmt::format("error: {}", e.what()), 2);
  } catch (const NumericalFailure& e) {
    return failed(fmt::format("numerical failure: {}", e.what()), 3);
  } catch (const RunInterrupted& e) {
    // Every process stopped at the same step, the checkpoint written.
    if (parallel::is_root()) fmt::print(stderr, "\nfinepack: interrupted: {}\n", e.what());
    return 130;
  } catch (const std::exception& e) {
    return failed(fmt::format("failed: {}", e.what()), 1);
  }
  return 0;
}
