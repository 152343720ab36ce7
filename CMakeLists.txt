cmake_minimum_required(VERSION 3.22)
project(terramech VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Vehicle-terrain mechanics: Bekker-Wong models, performance and synthesis")

set(TERRAMECH_IS_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(TERRAMECH_IS_TOP_LEVEL ON)
endif()

option(TERRAMECH_BUILD_CLI "Build the terramech command-line tool" ON)
option(TERRAMECH_BUILD_TESTS "Build the test suite" ${TERRAMECH_IS_TOP_LEVEL})
option(TERRAMECH_BUILD_BENCH "Build the benchmarks" ${TERRAMECH_IS_TOP_LEVEL})
option(TERRAMECH_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(TERRAMECH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TERRAMECH_INSTALL "Generate the install target" ${TERRAMECH_IS_TOP_LEVEL})
# The library and the tool compiled in batches of source files (CMake's unity build): a clean
# build parses the headers and compiles their inline code once a batch instead of once a file.
# The sanitize, fuzz and tidy presets build file by file, so that every file is checked on its
# own. Off by default when terramech is a subproject of another build.
option(TERRAMECH_UNITY_BUILD "Compile the library and the tool in unity batches"
  ${TERRAMECH_IS_TOP_LEVEL})
option(TERRAMECH_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; the fuzz preset)" OFF)
option(TERRAMECH_BUILD_PYTHON
  "Build the Python module when Python with NumPy and pybind11 are found (not for fuzzing)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_EXTENSIONS OFF)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(TerramechWarnings)

# Debian packages, found through their CMake config files.
find_package(yaml-cpp CONFIG REQUIRED)
find_package(Boost 1.74 CONFIG REQUIRED COMPONENTS headers)
find_package(Eigen3 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)  # the number formatter (io/format.hpp), header-only
find_package(nlohmann_json 3.10 CONFIG REQUIRED)  # the JSON value and writer (io/json.hpp)
find_package(Threads REQUIRED)  # design sweeps run on every core
# FFTW3 (libfftw3-dev) has no CMake package on Debian: the double-precision library itself.
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
# yaml-cpp and FFTW3 from the static archives Debian ships (libyaml-cpp.a, libfftw3.a, both
# position-independent): as shared libraries they cost every run of the tool ~1000 symbol
# lookups at start-up (README, "Start-up"). NLopt has no archive.
option(TERRAMECH_STATIC_DEPS "Link yaml-cpp and FFTW3 from their static archives when found" ON)
set(TERRAMECH_YAML_CPP_LINK yaml-cpp)
if(TERRAMECH_STATIC_DEPS)
  find_library(TERRAMECH_YAML_CPP_ARCHIVE libyaml-cpp.a)
  find_library(TERRAMECH_FFTW3_ARCHIVE libfftw3.a)
  # Debian's libyaml-cpp.a is not position-independent throughout (it cannot go into a shared
  # object), so a target whose property TERRAMECH_SHARED_DEPS is true (the Python module) links
  # the shared libraries instead.
  set(terramech_shared_deps "$<BOOL:$<TARGET_PROPERTY:TERRAMECH_SHARED_DEPS>>")
  if(TERRAMECH_YAML_CPP_ARCHIVE)
    set(TERRAMECH_YAML_CPP_LINK
      "$<IF:${terramech_shared_deps},yaml-cpp,${TERRAMECH_YAML_CPP_ARCHIVE}>")
  endif()
  if(TERRAMECH_FFTW3_ARCHIVE)
    set(FFTW3_LIBRARY "$<IF:${terramech_shared_deps},${FFTW3_LIBRARY},${TERRAMECH_FFTW3_ARCHIVE}>")
  endif()
endif()
find_package(GDAL CONFIG REQUIRED)  # raster file I/O: only the module terramech_gdal links it
# NLopt: the C++ API is the header nlopt.hpp (libnlopt-cxx-dev), inline over the C library.
# Every algorithm terramech uses is in the C library libnlopt.so (libnlopt-dev), which needs
# no C++ runtime: the C++ build libnlopt_cxx.so only adds StoGO and AGS, and its ~450 symbol
# lookups and static constructors cost every start-up of the tool (README, "Start-up").
find_path(NLOPT_HPP_DIR nlopt.hpp REQUIRED)
find_library(NLOPT_LIBRARY NAMES nlopt REQUIRED)

# Fuzzing instruments the whole library (coverage for libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer), so it is set before any target.
if(TERRAMECH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TERRAMECH_FUZZ needs clang (libFuzzer): configure with the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# One Python for the whole build (the module, its tests and the browser tests): Debian's
# /usr/bin/python3, where python3-numpy, python3-pytest and pybind11-dev install, unless one is
# given with -DPython3_EXECUTABLE (another python3 on PATH, such as a pyenv one, lacks them).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the build")
endif()
set(terramech_python_module OFF)
if(TERRAMECH_BUILD_PYTHON AND NOT TERRAMECH_FUZZ)
  set(terramech_python_module ON)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
endif()

include(GNUInstallDirs)
add_subdirectory(lib)
if(TERRAMECH_BUILD_CLI)
  find_package(CLI11 CONFIG REQUIRED)
  add_subdirectory(cli)
endif()
# The test suite and the benchmarks are skipped, with a message, when Catch2 or Google Benchmark
# is not installed (`bash scripts/install-deps.sh --core` installs only what the tool needs);
# `bash scripts/install-deps.sh` installs everything and they are built.
if(TERRAMECH_BUILD_TESTS)
  find_package(Catch2 CONFIG)
  if(Catch2_FOUND)
    enable_testing()
    add_subdirectory(tests)
  else()
    message(STATUS "terramech: the test suite is skipped: no Catch2 (catch2); "
      "bash scripts/install-deps.sh installs it (or -DTERRAMECH_BUILD_TESTS=OFF)")
  endif()
endif()
# The Python module links the library into a shared object: not with the fuzzing
# instrumentation; with the sanitizers, its tests preload their runtime (python/CMakeLists.txt).
if(terramech_python_module)
  add_subdirectory(python)
endif()
if(TERRAMECH_IS_TOP_LEVEL AND NOT TERRAMECH_FUZZ)
  add_subdirectory(examples)
endif()
if(TERRAMECH_FUZZ)
  add_subdirectory(fuzz)
endif()
if(TERRAMECH_BUILD_BENCH)
  find_package(benchmark CONFIG)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "terramech: the benchmarks are skipped: no Google Benchmark (libbenchmark-dev); "
      "bash scripts/install-deps.sh installs it (or -DTERRAMECH_BUILD_BENCH=OFF)")
  endif()
endif()
