#include "run/thread_policy.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

namespace finepack {

int run_threads(const CaseConfig& config, int requested, std::size_t n, int available) {
  constexpr std::size_t kParticlesPerThread = 2000;
  const int threads = requested > 0 ? requested : config.run.threads;
  if (threads > 0) return threads;
  return n < kParticlesPerThread ? 1 : available;
}

void use_threads(const CaseConfig& config, int requested, std::size_t n) {
  omp_set_num_threads(run_threads(config, requested, n, omp_get_max_threads()));
}

int machine_cores() {
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  return online > 0 ? static_cast<int>(online) : 1;
}

std::string oversubscription_warning(int processes, int threads, int cores) {
  if (static_cast<long long>(processes) * threads <= cores) return {};
  const std::string who = processes > 1
                              ? fmt::format("{} processes x {} threads", processes, threads)
                              : fmt::format("{} threads", threads);
  const std::string fix =
      processes > 1 ? fmt::format(
                          "run at most {} processes x threads here (e.g. `mpirun -np {} ... "
                          "--threads 1`, or fewer processes)",
                          cores, cores < processes ? cores : processes)
                    : fmt::format("use --threads {} or fewer", cores);
  return fmt::format(
      "{} on this machine's {} cores: oversubscribed. Each step waits at its hand-offs "
      "for threads the system has taken off their cores, so the run can be a hundred "
      "times slower than with one thread per core (the results are the same bits); {}",
      who, cores, fix);
}

}  // namespace finepack
