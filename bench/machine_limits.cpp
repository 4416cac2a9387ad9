// What this core can do at most, for docs/PERFORMANCE.md's "The limit of
// this machine": the clock (from a chain of dependent integer additions,
// one per cycle on every x86 core of the last decade); the throughput of
// the four-double AVX2 operations that bound the contact kernel (square
// root, division, multiplication, addition), each over eight independent
// chains, more than any of these units needs to stay busy, so that it times
// the unit's issue rate, not its latency; and the rate at which one thread
// streams memory, reading, and reading and writing back, an array far
// larger than the caches (what a step over a million spheres does).
//
//   build-bench/bench/finepack_machine_limits [million iterations]
//
// Run it on a quiet machine, with nothing else on the core. Without AVX2
// (a portable build) it says so and exits.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#if defined(__AVX2__)
#include <immintrin.h>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Nanoseconds per cycle: `iterations` rounds of eight dependent additions.
// The asm keeps the compiler from folding the chain into one multiply.
double ns_per_cycle(long iterations) {
  long x = 0;
  const auto start = Clock::now();
  for (long k = 0; k < iterations; ++k) {
    asm volatile(
        "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
        "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0"
        : "+r"(x));
  }
  return seconds_since(start) * 1e9 / (8.0 * static_cast<double>(iterations));
}

// Nanoseconds per operation of `op` on eight independent vectors, each
// its own variable (an array of them stayed in memory, and the loads and
// stores set the pace). The empty asm makes each vector opaque, so no
// operation is hoisted or dropped; `op` keeps every lane finite.
template <class Op>
double ns_per_op(long iterations, Op op) {
  __m256d v0 = _mm256_set1_pd(1.0), v1 = _mm256_set1_pd(1.125), v2 = _mm256_set1_pd(1.25),
          v3 = _mm256_set1_pd(1.375), v4 = _mm256_set1_pd(1.5), v5 = _mm256_set1_pd(1.625),
          v6 = _mm256_set1_pd(1.75), v7 = _mm256_set1_pd(1.875);
  const auto start = Clock::now();
  for (long k = 0; k < iterations; ++k) {
    v0 = op(v0), v1 = op(v1), v2 = op(v2), v3 = op(v3);
    v4 = op(v4), v5 = op(v5), v6 = op(v6), v7 = op(v7);
    asm volatile(""
                 : "+x"(v0), "+x"(v1), "+x"(v2), "+x"(v3), "+x"(v4), "+x"(v5), "+x"(v6), "+x"(v7));
  }
  const double ns = seconds_since(start) * 1e9 / (8.0 * static_cast<double>(iterations));
  const __m256d sum = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(v0, v1), _mm256_add_pd(v2, v3)),
                                    _mm256_add_pd(_mm256_add_pd(v4, v5), _mm256_add_pd(v6, v7)));
  if (_mm256_cvtsd_f64(sum) < 0.0) std::printf("never\n");  // keeps the results live
  return ns;
}

// Bytes per second of one thread's passes over `words` doubles: reading
// them (a sum), or reading and writing each back (a scale).
struct Streaming {
  double read, read_write;
};

Streaming stream_rates(std::size_t words, int passes) {
  std::vector<double> data(words, 1.0);
  const double bytes = 8.0 * static_cast<double>(words) * passes;
  auto start = Clock::now();
  __m256d sum0 = _mm256_setzero_pd(), sum1 = sum0, sum2 = sum0, sum3 = sum0;
  for (int p = 0; p < passes; ++p) {
    asm volatile("" ::: "memory");  // each pass reads memory again
    for (std::size_t k = 0; k + 16 <= words; k += 16) {
      sum0 = _mm256_add_pd(sum0, _mm256_loadu_pd(&data[k]));
      sum1 = _mm256_add_pd(sum1, _mm256_loadu_pd(&data[k + 4]));
      sum2 = _mm256_add_pd(sum2, _mm256_loadu_pd(&data[k + 8]));
      sum3 = _mm256_add_pd(sum3, _mm256_loadu_pd(&data[k + 12]));
    }
  }
  const double read = bytes / seconds_since(start);
  const __m256d total = _mm256_add_pd(_mm256_add_pd(sum0, sum1), _mm256_add_pd(sum2, sum3));
  if (_mm256_cvtsd_f64(total) < 0.0) std::printf("never\n");  // keeps the sums live
  const __m256d scale = _mm256_set1_pd(1.0000001);
  start = Clock::now();
  for (int p = 0; p < passes; ++p) {
    for (std::size_t k = 0; k + 4 <= words; k += 4)
      _mm256_storeu_pd(&data[k], _mm256_mul_pd(_mm256_loadu_pd(&data[k]), scale));
    // Each pass through memory: without this GCC may merge the passes into
    // one (five multiplies per element, one trip), which it may do lawfully.
    asm volatile("" ::: "memory");
  }
  const double read_write = 2.0 * bytes / seconds_since(start);
  if (data[words / 2] < 0.0) std::printf("never\n");
  return {read, read_write};
}

}  // namespace

int main(int argc, char** argv) {
  const long iterations = (argc > 1 ? std::atol(argv[1]) : 50) * 1'000'000L;
  if (iterations <= 0) {
    std::fprintf(stderr, "usage: %s [million iterations > 0]\n", argv[0]);
    return 2;
  }
  const double cycle = ns_per_cycle(iterations);
  const __m256d one = _mm256_set1_pd(1.0), half = _mm256_set1_pd(0.5);
  const __m256d near_one = _mm256_set1_pd(1.0000001);
  // sqrt and 1 / x of a value near 1 stay near 1; x * c with c a hair over
  // 1 and x + 0.5 grow slowly enough to stay finite for any run.
  const double sqrt_ns = ns_per_op(iterations, [&](__m256d x) { return _mm256_sqrt_pd(x); });
  const double div_ns = ns_per_op(iterations, [&](__m256d x) { return _mm256_div_pd(one, x); });
  const double mul_ns =
      ns_per_op(iterations, [&](__m256d x) { return _mm256_mul_pd(x, near_one); });
  const double add_ns = ns_per_op(iterations, [&](__m256d x) { return _mm256_add_pd(x, half); });
  // Whether square roots and divisions share a unit: the pair takes their
  // sum if they do, the larger of the two if not.
  const double both_ns =
      ns_per_op(iterations, [&](__m256d x) { return _mm256_div_pd(one, _mm256_sqrt_pd(x)); });
  std::printf("clock: %.3f ns per cycle (%.2f GHz)\n", cycle, 1.0 / cycle);
  std::printf("four-double op   ns per op   cycles per op\n");
  const struct {
    const char* name;
    double ns;
  } rows[] = {{"sqrt", sqrt_ns},
              {"division", div_ns},
              {"sqrt, division", both_ns},
              {"multiply", mul_ns},
              {"add", add_ns}};
  for (const auto& row : rows)
    std::printf("%-16s %11.3f %15.2f\n", row.name, row.ns, row.ns / cycle);
  const Streaming memory = stream_rates(std::size_t{1} << 27, 5);  // 1 GiB, five passes
  std::printf("memory, one thread, 1 GiB: read %.1f GB/s, read and write back %.1f GB/s\n",
              memory.read * 1e-9, memory.read_write * 1e-9);
  return 0;
}

#else

int main() {
  std::fprintf(
      stderr,
      "finepack_machine_limits needs AVX2 (build with FINEPACK_NATIVE=ON on such a machine)\n");
  return 1;
}

#endif
