// `finepack verify`: the physics checked against theory. Runs the
// verification suite of src/verify through the same engine and config path
// as any case, prints measured against expected values with their tolerance
// and PASS/FAIL, writes the plots and, with --markdown, the report
// (docs/VERIFICATION.md); exits 1 when any check fails.
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "config/config_error.hpp"
#include "verify/plots.hpp"
#include "verify/report.hpp"
#include "verify/suite.hpp"

namespace finepack {
namespace {

struct VerifyArgs {
  bool quick = false;
  std::string out_dir = "verify_out";
  std::string markdown;
  std::vector<std::string> only;
  bool no_plots = false;
};

// Every id of --only must name a family (a typo would silently run nothing).
void check_family_ids(const std::vector<std::string>& ids) {
  const std::vector<verify::Family> families = verify::all_families();
  for (const std::string& id : ids) {
    bool known = false;
    std::string names;
    for (const verify::Family& f : families) {
      known = known || f.id == id;
      names += (names.empty() ? "" : ", ") + f.id;
    }
    if (!known) {
      throw ConfigError(
          fmt::format("verify --only: no test family '{}' (families: {})", id, names));
    }
  }
}

int command_verify(const VerifyArgs& args) {
  check_family_ids(args.only);
  verify::SuiteOptions options;
  options.quick = args.quick;
  options.out_dir = args.out_dir;
  options.only = args.only;
  fmt::print("finepack verify{}: results in {}\n", args.quick ? " --quick" : "", args.out_dir);
  const verify::SuiteResult result = verify::run_suite(options);

  // With --markdown the plots go beside the report (verification/*.png), so
  // that its image links work; otherwise into the output folder.
  const std::filesystem::path md = args.markdown;
  const std::filesystem::path png_dir = md.empty() ? std::filesystem::path(args.out_dir) / "plots"
                                                   : md.parent_path() / "verification";
  if (!args.no_plots) {
    const verify::PlotStatus plot = verify::make_plots(options.out_dir / "data", png_dir);
    fmt::print("{}\n", plot.message);
  }
  if (!md.empty()) {
    verify::write_report(md, result, options, "verification");
    fmt::print("report written to {}\n", md.string());
  }
  const std::size_t failed = result.table.failures();
  fmt::print("\n{} checks, {} passed, {} failed, {:.1f} s\n", result.table.rows().size(),
             result.table.rows().size() - failed, failed, result.wall_s);
  if (failed > 0) fmt::print("\nFailed checks:\n{}", verify::failures_text(result.table));
  return failed == 0 ? 0 : 1;
}

}  // namespace

void add_verify_command(CLI::App& app, int& status) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "check the physics against theory (docs/VERIFICATION.md); exit 1 on a failure");
  cmd->add_flag("--quick", args->quick, "the CI subset (under a minute)");
  cmd->add_option("--out", args->out_dir, "output folder (cases, data, plots)")
      ->capture_default_str();
  cmd->add_option("--markdown", args->markdown,
                  "write the report here (docs/VERIFICATION.md), plots beside it in verification/");
  std::vector<std::string> ids;
  for (const verify::Family& f : verify::all_families()) ids.push_back(f.id);
  cmd->add_option("--only", args->only,
                  fmt::format("run only these test families: {}", fmt::join(ids, " ")));
  cmd->add_flag("--no-plots", args->no_plots, "skip the plots (no python needed)");
  cmd->callback([args, &status] { status = command_verify(*args); });
}

}  // namespace finepack
