// Tests run on one OpenMP thread unless they ask for more. ctest -j2 runs two
// tests side by side on two cores, and two multi-threaded ones make their
// threads wait at every barrier for each other's time slices (a 0.1 s test
// took 25 to 85 s). The thread-count tests set their counts themselves
// (omp_set_num_threads, --threads), which overrides this; so does
// OMP_NUM_THREADS in the environment.
#include <omp.h>

#include <cstdlib>

namespace {

const bool kOneThreadByDefault = [] {
  if (std::getenv("OMP_NUM_THREADS") == nullptr) omp_set_num_threads(1);
  return true;
}();

}  // namespace
