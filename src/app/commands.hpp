// The subcommands of the finepack executable, one file each.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "config/load_case.hpp"

namespace finepack {

// "--set key=value" arguments as overrides (ConfigError when malformed).
std::vector<Override> parse_overrides(const std::vector<std::string>& args);

struct RunArgs {
  std::string case_file;
  std::string out_dir;
  std::vector<std::string> overrides;
  int threads = 0;
  bool quiet = false;
  bool overwrite = false;
  std::string resume_dir;
};
int command_run(const RunArgs& args);

struct InfoArgs {
  std::string case_file;
  std::vector<std::string> overrides;
};
int command_info(const InfoArgs& args);

struct AnalyzeArgs {
  std::string particles_file;
  std::string case_file;
  std::vector<double> box;
  std::string out_dir;
};
int command_analyze(const AnalyzeArgs& args);

int command_params();

// Self-registering subcommands: each adds itself to the app and writes its
// exit status to `status` from its callback (exceptions propagate to main).
void add_verify_command(CLI::App& app, int& status);  // cmd_verify.cpp
void add_study_commands(CLI::App& app, int& status);  // cmd_study.cpp: study, plot

}  // namespace finepack
