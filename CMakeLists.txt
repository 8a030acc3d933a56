cmake_minimum_required(VERSION 3.20)
project(lrwalk VERSION 0.1.0 LANGUAGES CXX)

# ---- options ------------------------------------------------------------------------------------
option(LRWALK_BUILD_TESTS "Build the GoogleTest suite (skipped when GoogleTest is missing)" ON)
option(LRWALK_BUILD_BENCHMARKS "Build the Google Benchmark suite (skipped when Google Benchmark is missing)" ON)
option(LRWALK_NATIVE "Compile for this CPU (-march=native); results may then differ across machines" OFF)
option(LRWALK_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# the Python module (python/) links the static libraries into a shared object
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Floating point: no -ffast-math, no FMA contraction, one documented instruction set, so that a run
# gives the same bits on every x86-64 machine (docs/ARCHITECTURE.md, "Determinism").
set(LRWALK_ARCH_FLAGS -march=x86-64-v2)
if(LRWALK_NATIVE)
  set(LRWALK_ARCH_FLAGS -march=native)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                    -ffp-contract=off ${LRWALK_ARCH_FLAGS})
if(LRWALK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies (Debian packages, see scripts/setup.sh) ---------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
# Open Dynamics Engine (the 3D Flame model, docs/MODEL3D.md): Debian's libode-dev, double precision.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# Google Highway (Debian's libhwy-dev): portable SIMD with runtime dispatch for the batched 2D
# kernels (docs/ARCHITECTURE.md, "SIMD lanes")
find_package(hwy REQUIRED)

# ---- the library --------------------------------------------------------------------------------
file(GLOB_RECURSE LRWALK_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(lrwalk_lib STATIC ${LRWALK_SOURCES})
target_include_directories(lrwalk_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
# yaml-cpp and Eigen headers are third-party: keep their warnings out of ours.
target_include_directories(lrwalk_lib SYSTEM PUBLIC ${YAML_CPP_INCLUDE_DIR})
target_link_libraries(lrwalk_lib PUBLIC Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX PkgConfig::ODE hwy::hwy)
# the Highway kernel files re-include themselves by their path from the source root
target_include_directories(lrwalk_lib PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(lrwalk_lib PUBLIC LRWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# ---- distributed evaluation over MPI (docs/CLUSTER.md) -------------------------------------------
# On by default when MPI is found (Debian's libopenmpi-dev); -DLRWALK_MPI=OFF builds without it
# (src/parallel/mpi_evaluator.cpp then makes every process rank 0 of 1).
option(LRWALK_MPI "Distributed evaluation over MPI when MPI is found" ON)
set(LRWALK_HAVE_MPI OFF)
if(LRWALK_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(LRWALK_HAVE_MPI ON)
    target_link_libraries(lrwalk_lib PUBLIC MPI::MPI_CXX)
    # only the C API is used: keep the deprecated C++ bindings out
    target_compile_definitions(lrwalk_lib PUBLIC LRWALK_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  else()
    message(STATUS "lrwalk: MPI not found; building without distributed evaluation")
  endif()
endif()
message(STATUS "lrwalk: MPI support ${LRWALK_HAVE_MPI}")

# ---- the command-line tool ----------------------------------------------------------------------
file(GLOB LRWALK_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/*.cpp)
add_executable(lrwalk ${LRWALK_APP_SOURCES})
target_link_libraries(lrwalk PRIVATE lrwalk_lib CLI11::CLI11)

# ---- the Python module `lrwalk` (python/CMakeLists.txt; LRWALK_PYTHON) ---------------------------
add_subdirectory(python)

# ---- tests and benchmarks -----------------------------------------------------------------------
# Optional: skipped with a message when their package is missing (scripts/lrwalk installs only
# what the binary needs; scripts/setup.sh --tests the rest).
function(lrwalk_optional_package option package)
  if(${option})
    find_package(${package} QUIET)
    if(NOT ${package}_FOUND)
      message(STATUS "lrwalk: ${package} not found; ${option} is off (scripts/setup.sh --tests)")
      set(${option} OFF PARENT_SCOPE)
    endif()
  endif()
endfunction()
lrwalk_optional_package(LRWALK_BUILD_TESTS GTest)
lrwalk_optional_package(LRWALK_BUILD_BENCHMARKS benchmark)

if(LRWALK_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  file(GLOB_RECURSE LRWALK_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(lrwalk_tests ${LRWALK_TEST_SOURCES})
  target_link_libraries(lrwalk_tests PRIVATE lrwalk_lib GTest::gtest GTest::gtest_main)
  target_compile_definitions(lrwalk_tests PRIVATE LRWALK_BINARY="$<TARGET_FILE:lrwalk>")
  add_dependencies(lrwalk_tests lrwalk)
  gtest_discover_tests(lrwalk_tests DISCOVERY_TIMEOUT 60)
endif()

if(LRWALK_BUILD_BENCHMARKS)
  file(GLOB LRWALK_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/bench/*.cpp)
  add_executable(lrwalk_bench ${LRWALK_BENCH_SOURCES})
  target_link_libraries(lrwalk_bench PRIVATE lrwalk_lib benchmark::benchmark)
endif()
