#include "study/case_over_processes.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

#include "config/config_error.hpp"
#include "files/json_file.hpp"
#include "run/checkpoint.hpp"
#include "run/run_case.hpp"
#include "study/child_program.hpp"

namespace finepack {

namespace fs = std::filesystem;

void check_mpirun_usable() {
  if (find_on_path("mpirun").empty()) {
    throw ConfigError(
        "--processes runs each case under mpirun, which is not on PATH (Debian: apt-get install "
        "openmpi-bin)");
  }
  const auto set = [](const char* name) {
    const char* v = std::getenv(name);
    return v != nullptr && *v != '\0';
  };
  if (geteuid() == 0 && !(set("OMPI_ALLOW_RUN_AS_ROOT") && set("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"))) {
    throw ConfigError(
        "--processes as root: OpenMPI's mpirun refuses to start unless "
        "OMPI_ALLOW_RUN_AS_ROOT=1 and OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 are set");
  }
}

nlohmann::json run_case_over_processes(const CaseLaunch& launch) {
  std::vector<std::string> argv{find_on_path("mpirun").string(), "-np",
                                std::to_string(launch.processes)};
  if (launch.share_cores) argv.insert(argv.end(), {"--bind-to", "none"});
  argv.insert(argv.end(), {this_executable().string(), "run"});
  if (launch.resume) {
    argv.insert(argv.end(), {"--resume", launch.out_dir.string()});
  } else {
    if (!launch.base_file.empty()) argv.push_back(launch.base_file);
    for (const Override& o : launch.overrides) {
      argv.insert(argv.end(), {"--set", o.key + "=" + o.value});
    }
    argv.insert(argv.end(), {"--out", launch.out_dir.string(), "--overwrite"});
  }
  if (launch.threads > 0) argv.insert(argv.end(), {"--threads", std::to_string(launch.threads)});
  if (launch.quiet) argv.push_back("--quiet");

  const ChildEnd end = run_program_passing_stop(argv);
  // A finished run's summary is written last; `finepack run` exits 1 after
  // a finished run that lost contact history, which is still a result.
  const fs::path summary = launch.out_dir / "summary.json";
  if (end.status == 0 || (end.status == 1 && fs::exists(summary))) {
    if (std::optional<nlohmann::json> s = read_json_file(summary)) return *s;
  }
  // mpirun's status once its processes stopped on the signal is not
  // theirs; the checkpoint they left tells.
  if (end.stopped && fs::exists(launch.out_dir / kCheckpointFile)) {
    throw RunInterrupted(fmt::format("stopped; the state is saved in {}", launch.out_dir.string()));
  }
  throw std::runtime_error(fmt::format("mpirun -np {} finepack run exited with status {}",
                                       launch.processes, end.status));
}

}  // namespace finepack
