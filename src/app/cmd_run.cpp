#include "app/commands.hpp"
#include "config/load_case.hpp"
#include "run/run_case.hpp"

namespace finepack {

std::vector<Override> parse_overrides(const std::vector<std::string>& args) {
  std::vector<Override> out;
  for (const std::string& a : args) out.push_back(parse_override(a));
  return out;
}

int command_run(const RunArgs& args) {
  RunOptions options;
  options.out_dir = args.out_dir;
  options.quiet = args.quiet;
  options.overwrite = args.overwrite;
  options.threads = args.threads;
  const RunResult r =
      args.resume_dir.empty()
          ? run_case(load_case(args.case_file, parse_overrides(args.overrides)), options)
          : resume_run(args.resume_dir, options);
  return r.summary.value("history_lost", 0) == 0 ? 0 : 1;
}

}  // namespace finepack
