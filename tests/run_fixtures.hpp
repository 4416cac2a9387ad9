// Runs of a case in the tests: the options of a quiet run into a folder.
#pragma once

#include <filesystem>

#include "run/run_case.hpp"

namespace finepack::testing {

inline RunOptions quiet(const std::filesystem::path& dir, int threads) {
  RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  o.threads = threads;
  return o;
}

}  // namespace finepack::testing
