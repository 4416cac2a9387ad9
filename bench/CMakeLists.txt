# Google Benchmark micro-benchmarks: cmake -DFINEPACK_BENCH=ON, then
# build/bench/finepack_micro --benchmark_repetitions=5
find_package(benchmark REQUIRED)
add_executable(finepack_micro micro_benchmarks.cpp)
target_link_libraries(finepack_micro PRIVATE finepack_core benchmark::benchmark)

# One cache line passed between cores 0 and 1: what every line the two
# threads of a step share costs. build/bench/finepack_core_handoff
find_package(Threads REQUIRED)
add_executable(finepack_core_handoff core_handoff.cpp)
target_link_libraries(finepack_core_handoff PRIVATE Threads::Threads)

# The clock, the AVX2 square root, division, multiply and add rates that
# bound the contact kernel, and one thread's memory rate (docs/PERFORMANCE.md,
# "The limit of this machine"). build/bench/finepack_machine_limits
add_executable(finepack_machine_limits machine_limits.cpp)
if(FINEPACK_NATIVE)
  target_compile_options(finepack_machine_limits PRIVATE -march=native)
endif()
