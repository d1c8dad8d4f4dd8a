cmake_minimum_required(VERSION 3.25)
project(animat VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The first-party plugins are shared modules that link the project's static libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The default build is portable: the solver's lane loops are dispatched at run time
# (base/lane_dispatch.h), so one binary runs on every x86-64 at full width, and every
# build gives the same bits. ANIMAT_NATIVE_ARCH compiles the rest for the building CPU (a binary
# only that CPU runs); ANIMAT_DISPATCH=OFF leaves the lane loops at the build's own target.
option(ANIMAT_NATIVE_ARCH "Compile for the building machine's CPU (-march=native)" OFF)
option(ANIMAT_DISPATCH "Dispatch the solver's lane loops at run time (x86-64, GCC)" ON)
option(ANIMAT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ANIMAT_BUILD_BENCH "Build the Google Benchmark executable animat_bench" ON)
option(ANIMAT_BUILD_PYTHON "Build the Python module (where pybind11 and Python 3 are found)" ON)

# Every dependency is a Debian package (see README.md); nothing is vendored or downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog 1.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(box2d 2.4.1 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(MPI COMPONENTS C)  # optional: one evolution run across processes (engine/cli/cli_mpi.h)

option(ANIMAT_BUILD_FUZZERS "Build only the libFuzzer targets (tests/fuzz; needs clang)" OFF)
if(ANIMAT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
  return()
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer on every target, plugin modules and tests
# included (CI runs the fast unit tests so). Any report ends the program: a report is a bug.
option(ANIMAT_SANITIZE "Build every target with -fsanitize=address,undefined" OFF)
if(ANIMAT_SANITIZE)
  set(animat_sanitize_flags -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_compile_options(${animat_sanitize_flags})
  add_link_options(${animat_sanitize_flags})
endif()

# Warnings and architecture flags for project code only, through an interface target.
add_library(animat_flags INTERFACE)
# -fno-math-errno: nothing reads errno after sqrt, and without it GCC will not vectorise sqrt.
# -ffp-contract=off: whether a * b + c becomes one fused multiply-add is otherwise the compiler's
# choice per target and per loop shape, and results must not depend on the build.
target_compile_options(animat_flags INTERFACE -Wall -Wextra -Werror -fno-math-errno
  -ffp-contract=off)
# GCC 12 warns falsely inside its own AVX-512 headers (_mm512_undefined_ps in avx512fintrin.h)
# once Eigen's packet min/max or reductions are inlined, whenever the target has AVX-512 (from
# ANIMAT_NATIVE_ARCH or a -march in CMAKE_CXX_FLAGS); the warning is not about our code.
include(CheckCXXSourceCompiles)
check_cxx_source_compiles("#ifndef __AVX512F__\n#error\n#endif\nint main() { return 0; }"
  ANIMAT_TARGET_HAS_AVX512)
if(ANIMAT_TARGET_HAS_AVX512 OR ANIMAT_NATIVE_ARCH)
  target_compile_options(animat_flags INTERFACE -Wno-maybe-uninitialized)
endif()
# The sanitizers' instrumentation makes GCC 12 warn falsely of uninitialised members inside
# libstdc++ (std::regex's std::function states); the sanitizer itself checks what is read.
if(ANIMAT_SANITIZE)
  target_compile_options(animat_flags INTERFACE -Wno-maybe-uninitialized)
endif()
if(ANIMAT_DISPATCH)
  target_compile_definitions(animat_flags INTERFACE ANIMAT_DISPATCH=1)
endif()
if(ANIMAT_NATIVE_ARCH)
  target_compile_options(animat_flags INTERFACE -march=native)
endif()
target_include_directories(animat_flags INTERFACE ${PROJECT_SOURCE_DIR})

add_subdirectory(base)
add_subdirectory(genome)
add_subdirectory(engine)
add_subdirectory(physics_native)
add_subdirectory(physics_box2d)
add_subdirectory(plugins)
add_subdirectory(engine/cli)

if(ANIMAT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(ANIMAT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(ANIMAT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
