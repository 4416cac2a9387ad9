// `finepack study` (run the paper's 36 cases or a study file, resumable) and
// `finepack plot` (the paper's figures from a study folder).
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "app/commands.hpp"
#include "config/config_error.hpp"
#include "study/child_program.hpp"
#include "study/paper_study.hpp"
#include "study/plot_launcher.hpp"
#include "study/study_file.hpp"
#include "study/study_runner.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

struct StudyArgs {
  std::string study;  // "paper" or a study file
  std::string scale = "quick";
  std::string out_dir;
  int jobs = 1;
  int threads = 0;
  int processes = 1;
  int seeds = 0;  // 0: the study file's (1 for the paper)
  std::vector<std::string> overrides;
  std::vector<std::string> only;
  bool list = false;
  bool quiet = false;
};

struct PlotArgs {
  std::string study_dir;
  std::string out_dir;
  std::vector<std::string> formats;
  std::vector<std::string> pictures;
};

Study load_study(const StudyArgs& a, bool scale_given) {
  if (a.study == "paper") return paper_study(parse_paper_scale(a.scale));
  if (scale_given) {
    throw ConfigError(
        "--scale applies to the paper study; in a study file write paper = \"quick\" or \"full\"");
  }
  if (!fs::exists(a.study)) {
    throw ConfigError(fmt::format("'{}' is neither 'paper' nor an existing study file", a.study));
  }
  return load_study_file(a.study);
}

void list_cases(const Study& study) {
  fmt::print("study {} ({} cases, base: {})\n", study.name, study.cases.size(),
             study.base_file.empty() ? "the built-in default case" : study.base_file);
  for (const StudyCase& c : study.cases) {
    std::string sets;
    for (const Override& o : c.overrides) sets += fmt::format(" {}={}", o.key, o.value);
    fmt::print("  {}:{}\n", c.name, sets);
  }
}

int command_study(const StudyArgs& a, bool scale_given) {
  const std::vector<Override> extra = parse_overrides(a.overrides);
  const Study loaded = load_study(a, scale_given);
  const Study study = with_seeds(loaded, a.seeds > 0 ? a.seeds : loaded.seeds, extra);
  if (a.list) {
    list_cases(study);
    return 0;
  }
  StudyOptions o;
  o.out_dir = a.out_dir.empty() ? fs::path("runs") / study.name : fs::path(a.out_dir);
  o.jobs = a.jobs;
  o.threads = a.threads;
  o.processes = a.processes;
  o.quiet = a.quiet;
  o.extra = extra;
  o.only = a.only;
  const StudyReport r = run_study(study, o);
  if (r.interrupted) return 130;  // like an interrupted `finepack run`
  return r.failed.empty() ? 0 : 1;
}

int command_plot(const PlotArgs& a) {
  const fs::path script = find_plot_script();
  const std::string python = plot_interpreter();
  if (!fs::exists(python)) {
    throw ConfigError(
        fmt::format("{} not found; install Debian's python3-numpy and python3-matplotlib "
                    "(apt-get install python3-matplotlib), or set FINEPACK_PYTHON",
                    python));
  }
  std::vector<std::string> argv{python, script.string(), a.study_dir};
  if (!a.out_dir.empty()) argv.insert(argv.end(), {"--out", a.out_dir});
  if (!a.formats.empty()) {
    argv.push_back("--formats");
    argv.insert(argv.end(), a.formats.begin(), a.formats.end());
  }
  if (!a.pictures.empty()) {
    argv.push_back("--pictures");
    argv.insert(argv.end(), a.pictures.begin(), a.pictures.end());
  }
  return run_program(argv);
}

}  // namespace

void add_study_commands(CLI::App& app, int& status) {
  // Owned by the callbacks, which outlive this function (CLI11 keeps them).
  auto study = std::make_shared<StudyArgs>();
  CLI::App* s = app.add_subcommand("study",
                                   "run a study: 'paper' (the paper's 36 cases) or a study file; "
                                   "resumes, skipping finished cases");
  s->add_option("study", study->study, "'paper' or a study file (TOML)")->required();
  CLI::Option* scale = s->add_option("--scale", study->scale,
                                     "paper study: quick (720 spheres, <1 h on one core) "
                                     "or full (the paper's 4500 spheres)")
                           ->check(CLI::IsMember({"quick", "full"}));
  s->add_option("--out", study->out_dir, "study folder (default: runs/<study name>)");
  s->add_option("--jobs", study->jobs,
                "cases run at once, each single-threaded (default 1: one case on all cores)")
      ->check(CLI::PositiveNumber);
  s->add_option("--threads", study->threads,
                "threads per case (default: all cores with --jobs 1, else 1)")
      ->check(CLI::NonNegativeNumber);
  s->add_option("--processes", study->processes,
                "processes per case: above 1, each case runs under mpirun -np N, one thread "
                "each unless --threads (the same results)")
      ->check(CLI::PositiveNumber);
  s->add_option("--seeds", study->seeds,
                "insertion seeds per case: the case's own seed s, then s+1 ... (cases "
                "<name>.s2 ...); default: the study file's `seeds`, else 1")
      ->check(CLI::Range(1, 1000));
  s->add_option("--set", study->overrides,
                "override a config key in every case, e.g. --set material.min_separation=4e-10")
      ->take_all();
  s->add_option("--only", study->only,
                "run only the cases whose names contain one of these, e.g. --only mono gauss75")
      ->take_all();
  s->add_flag("--list", study->list, "print the cases and their overrides; run nothing");
  s->add_flag("--quiet", study->quiet, "no progress lines");
  s->callback([study, scale, &status] { status = command_study(*study, scale->count() > 0); });

  auto plot = std::make_shared<PlotArgs>();
  CLI::App* p = app.add_subcommand(
      "plot", "draw the paper's figures and pictures from a study folder (Python 3, matplotlib)");
  p->add_option("study_dir", plot->study_dir, "study folder written by `finepack study`")
      ->required()
      ->check(CLI::ExistingDirectory);
  p->add_option("--out", plot->out_dir, "figure folder (default: <study_dir>/figures)");
  p->add_option("--formats", plot->formats, "file formats (default: png svg)")->take_all();
  p->add_option(
       "--pictures", plot->pictures,
       "cases to picture at start, middle and end (default: mono50, bi50-100_8-2, gauss75_S5, "
       "or the first case)")
      ->take_all();
  p->callback([plot, &status] { status = command_plot(*plot); });
}

}  // namespace finepack
