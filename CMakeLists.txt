cmake_minimum_required(VERSION 3.25)
project(finepack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FINEPACK_TESTS "Build the GoogleTest suite" ON)
option(FINEPACK_BENCH "Build the benchmarks" OFF)
option(FINEPACK_NATIVE "Use this machine's vector units (-march=native); off for a portable binary" ON)
option(FINEPACK_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
option(FINEPACK_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(FINEPACK_PYTHON "Build the Python module (python/, needs pybind11-dev and python3-dev)" ON)

if(FINEPACK_FUZZ)
  # Coverage instrumentation for the whole library, so the fuzzers are guided
  # by the parsers' branches (the targets themselves link -fsanitize=fuzzer).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(FINEPACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
# Domain decomposition over several processes (mpirun); a run without
# mpirun never starts MPI.
find_package(MPI REQUIRED COMPONENTS CXX)

# The engine: every source under src/ except the command-line front end.
file(GLOB_RECURSE FINEPACK_LIB_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER FINEPACK_LIB_SOURCES EXCLUDE REGEX "/src/app/")
# The build's version, commit and type (core/build_info.hpp), written at
# every build and changed only with them.
set(FINEPACK_BUILD_INFO ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(finepack_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${FINEPACK_BUILD_INFO}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=$<IF:$<CONFIG:>,none,$<CONFIG>>
          -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${FINEPACK_BUILD_INFO}
  COMMENT "finepack build info")
add_library(finepack_core STATIC ${FINEPACK_LIB_SOURCES} ${FINEPACK_BUILD_INFO})
add_dependencies(finepack_core finepack_build_info)
target_include_directories(finepack_core PUBLIC src)
target_compile_options(finepack_core PUBLIC -Wall -Wextra -Wpedantic)
# No -ffast-math: results must be reproducible and IEEE-exact across thread counts.
target_compile_options(finepack_core PRIVATE $<$<CONFIG:Release>:-O3>)
# sqrt without the errno branch and selects that may evaluate a division whose
# result is discarded: the same IEEE results, and loops with sqrt and ?: vectorise.
# No contraction into FMA: a vectorised loop and its scalar remainder then
# round alike, and a build with or without -march=native gives the same numbers.
target_compile_options(finepack_core PUBLIC -fno-math-errno -fno-trapping-math -ffp-contract=off)
if(FINEPACK_NATIVE)
  target_compile_options(finepack_core PUBLIC -march=native)
else()
  # Without AVX, GCC notes that passing the 32-byte vectors of
  # engine/pair_terms.hpp by value has another ABI; those functions are all
  # inline, so no call crosses into code built otherwise.
  target_compile_options(finepack_core PUBLIC -Wno-psabi)
endif()
target_link_libraries(finepack_core PUBLIC OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json fmt::fmt MPI::MPI_CXX)
target_compile_definitions(finepack_core PUBLIC FINEPACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The module loads into an interpreter built without sanitizers or libFuzzer.
if(FINEPACK_SANITIZE OR FINEPACK_FUZZ)
  set(FINEPACK_PYTHON OFF)
endif()
if(FINEPACK_PYTHON)
  # The module links the engine into a shared object. Without semantic
  # interposition the position-independent code is optimised as the
  # executable's (calls inside the library stay direct and inlinable).
  set_target_properties(finepack_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(finepack_core PRIVATE -fno-semantic-interposition)
  add_subdirectory(python)
endif()

file(GLOB FINEPACK_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(finepack ${FINEPACK_APP_SOURCES})
target_link_libraries(finepack PRIVATE finepack_core CLI11::CLI11)

if(FINEPACK_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB FINEPACK_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(finepack_tests ${FINEPACK_TEST_SOURCES})
  target_link_libraries(finepack_tests PRIVATE finepack_core GTest::gtest_main)
  include(GoogleTest)
  # Tests run on one OpenMP thread unless they ask for more (see
  # tests/test_threads_default.cpp).
  gtest_discover_tests(finepack_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "FINEPACK_BIN=$<TARGET_FILE:finepack>")
  add_dependencies(finepack_tests finepack)
  if(TARGET _finepack)
    # The module's tests (tests/python), with Debian's pytest, on the module
    # just built.
    add_test(NAME python COMMAND ${FINEPACK_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                 ${CMAKE_SOURCE_DIR}/tests/python)
    set_tests_properties(python PROPERTIES ENVIRONMENT
                         "PYTHONPATH=${FINEPACK_PYTHON_DIR};FINEPACK_BIN=$<TARGET_FILE:finepack>")
  endif()
endif()

if(FINEPACK_FUZZ)
  add_subdirectory(fuzz)
endif()

if(FINEPACK_BENCH)
  add_subdirectory(bench)
endif()

# Runs over several processes, with mpirun (not under the sanitizers, which
# report OpenMPI's own allocations).
if(FINEPACK_TESTS AND NOT FINEPACK_SANITIZE)
  find_program(MPIRUN mpirun)
  if(MPIRUN)
    add_test(NAME MpiSameBits
             COMMAND ${CMAKE_SOURCE_DIR}/tests/mpi_check.sh $<TARGET_FILE:finepack> ${CMAKE_SOURCE_DIR})
  endif()
endif()

# Real ParaView, when installed (Debian's paraview and xvfb): the VTU/PVD
# outputs must open in the tool users view them with.
if(FINEPACK_TESTS)
  find_program(PVBATCH pvbatch)
  find_program(XVFB_RUN xvfb-run)
  if(PVBATCH AND XVFB_RUN)
    add_test(NAME ParaViewOpensOutputs
             COMMAND ${CMAKE_SOURCE_DIR}/tests/paraview_check.sh $<TARGET_FILE:finepack> ${CMAKE_SOURCE_DIR})
  endif()
endif()
