// Other programs that finepack starts and waits for: `finepack plot` hands
// the drawing to Python, and a study's case over several processes is an
// mpirun of this very executable.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace finepack {

// This executable's path (/proc/self/exe); empty when it cannot be read.
std::filesystem::path this_executable();

// The first `name` on PATH that can be executed; empty when there is none.
std::filesystem::path find_on_path(std::string_view name);

// Runs argv[0] with the arguments and waits: its exit status, 128 + signal
// when it was killed, 127 when it could not start.
int run_program(const std::vector<std::string>& argv);

// The same, for a child that stops cleanly on SIGTERM (mpirun, which passes
// it to its processes): the child runs in a process group of its own with
// its standard input from /dev/null, and a SIGINT or SIGTERM that reaches
// finepack meanwhile is passed to it once, as SIGTERM. Ctrl-C thus stops
// the child through finepack alone, never twice.
struct ChildEnd {
  int status = 0;        // as run_program's
  bool stopped = false;  // a stop signal was passed to it
};
ChildEnd run_program_passing_stop(const std::vector<std::string>& argv);

}  // namespace finepack
