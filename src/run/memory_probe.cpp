#include "run/memory_probe.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <fstream>

namespace finepack {

std::size_t peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);  // KiB on Linux
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");  // in pages
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

}  // namespace finepack
