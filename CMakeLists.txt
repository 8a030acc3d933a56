cmake_minimum_required(VERSION 3.20)
project(lrwalk VERSION 0.1.0 LANGUAGES CXX)

# ---- options ------------------------------------------------------------------------------------
option(LRWALK_BUILD_TESTS "Build the GoogleTest suite (skipped when GoogleTest is missing)" ON)
option(LRWALK_BUILD_BENCHMARKS "Build the Google Benchmark suite (skipped when Google Benchmark is missing)" ON)
option(LRWALK_NATIVE "Compile for this CPU (-march=native); results may then differ across machines" OFF)
# scripts/test.sh builds the tests so in CI (at -O1, without MPI); a finding aborts the test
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
include(GNUInstallDirs)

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
  # undefined behaviour stops the program (no recovery), and a double out of range of the integer
  # it is converted to counts as such
  set(LRWALK_SANITIZERS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  add_compile_options(${LRWALK_SANITIZERS} -fno-omit-frame-pointer)
  add_link_options(${LRWALK_SANITIZERS})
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

# ---- the modules --------------------------------------------------------------------------------
# One static library per folder of src/ and include/lrwalk/, linked with exactly the edges of the
# layering (docs/ARCHITECTURE.md, "Which module may use which"). A module compiles against its own
# headers and those of the modules it links (each module's include/lrwalk/<name> is exposed
# through a directory of its own under the build tree), so an include across a forbidden edge
# fails to build. PUBLIC: the module's headers include the dependency's; PRIVATE: only its sources.
set(LRWALK_MODULE_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/module_include)
function(lrwalk_module name)
  cmake_parse_arguments(M "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(lrwalk_${name} STATIC ${sources})
  set(dir ${LRWALK_MODULE_INCLUDE_ROOT}/${name})
  file(MAKE_DIRECTORY ${dir}/lrwalk)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/lrwalk/${name} ${dir}/lrwalk/${name} SYMBOLIC)
  target_include_directories(lrwalk_${name} PUBLIC ${dir})
  target_link_libraries(lrwalk_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
endfunction()

lrwalk_module(core PUBLIC yaml-cpp hwy::hwy)
# the Highway kernel files re-include themselves by their path from the source root
target_include_directories(lrwalk_core PRIVATE ${PROJECT_SOURCE_DIR})
# yaml-cpp headers are third-party: keep their warnings out of ours.
target_include_directories(lrwalk_core SYSTEM PUBLIC ${YAML_CPP_INCLUDE_DIR})
lrwalk_module(terrain PUBLIC lrwalk_core)
lrwalk_module(control PUBLIC lrwalk_core Eigen3::Eigen)
target_include_directories(lrwalk_control PRIVATE ${PROJECT_SOURCE_DIR})  # Highway re-includes
lrwalk_module(model2d PUBLIC lrwalk_terrain lrwalk_core Eigen3::Eigen)
target_include_directories(lrwalk_model2d PRIVATE ${PROJECT_SOURCE_DIR})  # Highway re-includes
lrwalk_module(model3d PUBLIC lrwalk_terrain lrwalk_core Eigen3::Eigen PkgConfig::ODE)
lrwalk_module(trial PUBLIC lrwalk_model2d lrwalk_control lrwalk_terrain lrwalk_core
                    PRIVATE OpenMP::OpenMP_CXX)
lrwalk_module(trial3d PUBLIC lrwalk_trial lrwalk_model3d lrwalk_control lrwalk_terrain lrwalk_core)
lrwalk_module(walker PUBLIC lrwalk_control PRIVATE lrwalk_trial lrwalk_trial3d)
lrwalk_module(parallel PUBLIC lrwalk_trial lrwalk_control lrwalk_core CLI11::CLI11
                       PRIVATE OpenMP::OpenMP_CXX)
lrwalk_module(evolve PUBLIC lrwalk_parallel lrwalk_walker lrwalk_trial3d lrwalk_trial
                     lrwalk_control lrwalk_terrain lrwalk_core)
lrwalk_module(sim PUBLIC lrwalk_model2d lrwalk_terrain lrwalk_core)
# The data (terrain presets, masks, shipped genotypes and configs) is found at run time relative
# to the executable (core/data_dir.hpp): installed in <prefix>/share/lrwalk, and for the build
# tree's binaries through links build/share/lrwalk/{terrain,configs} to the source tree.
file(RELATIVE_PATH LRWALK_DATA_FROM_BIN /p/${CMAKE_INSTALL_BINDIR} /p/${CMAKE_INSTALL_DATADIR}/lrwalk)
target_compile_definitions(lrwalk_core PRIVATE LRWALK_DATA_FROM_BIN="${LRWALK_DATA_FROM_BIN}")
set(LRWALK_DATA_DIRS terrain configs)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/lrwalk)
foreach(d IN LISTS LRWALK_DATA_DIRS)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${d} ${PROJECT_BINARY_DIR}/share/lrwalk/${d} SYMBOLIC)
endforeach()
set(LRWALK_MODULES lrwalk_core lrwalk_terrain lrwalk_control lrwalk_model2d lrwalk_model3d
    lrwalk_trial lrwalk_trial3d lrwalk_walker lrwalk_parallel lrwalk_evolve lrwalk_sim)

# ---- distributed evaluation over MPI (docs/CLUSTER.md) -------------------------------------------
# On by default when MPI is found (Debian's libopenmpi-dev); -DLRWALK_MPI=OFF builds without it
# (src/parallel/mpi_evaluator.cpp then makes every process rank 0 of 1).
option(LRWALK_MPI "Distributed evaluation over MPI when MPI is found" ON)
set(LRWALK_HAVE_MPI OFF)
if(LRWALK_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(LRWALK_HAVE_MPI ON)
    target_link_libraries(lrwalk_parallel PRIVATE MPI::MPI_CXX)
    # only the C API is used: keep the deprecated C++ bindings out
    target_compile_definitions(lrwalk_parallel PRIVATE LRWALK_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  else()
    message(STATUS "lrwalk: MPI not found; building without distributed evaluation")
  endif()
endif()
message(STATUS "lrwalk: MPI support ${LRWALK_HAVE_MPI}")
# the MPI fault-injection hook (LRWALK_TEST_MPI_FAULT, tests/python/test_mpi.py) exists only in
# builds with the tests
if(LRWALK_BUILD_TESTS)
  target_compile_definitions(lrwalk_parallel PRIVATE LRWALK_TEST_HOOKS)
endif()

# ---- the command-line tool ----------------------------------------------------------------------
file(GLOB LRWALK_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/*.cpp)
add_executable(lrwalk ${LRWALK_APP_SOURCES})
target_link_libraries(lrwalk PRIVATE ${LRWALK_MODULES} CLI11::CLI11)
# the version is project(VERSION), written nowhere else
set_source_files_properties(${PROJECT_SOURCE_DIR}/apps/lrwalk.cpp PROPERTIES
                            COMPILE_DEFINITIONS LRWALK_VERSION="${PROJECT_VERSION}")
# The command-line glue is not where a run spends its time (the libraries are): -O2 instead of
# -O3 cuts its build by a third; floating point gives the same bits at any -O (no -ffast-math).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(lrwalk PRIVATE -O2)
endif()

# ---- install: cmake --install <build> --prefix P -> P/bin/lrwalk, P/share/lrwalk/ -------------
install(TARGETS lrwalk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(d IN LISTS LRWALK_DATA_DIRS)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${d}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lrwalk/${d})
endforeach()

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
  # a test binary of some of the files (the sanitizer build of scripts/test.sh): tests/<name>_test.cpp,
  # where a name may be a glob (evolve*: evolve_test.cpp, evolve_checkpoint_test.cpp, ...)
  set(LRWALK_TEST_FILES "" CACHE STRING "Only these test files, by name or glob (config;terrain*: tests/config_test.cpp, tests/terrain*_test.cpp); empty: all")
  if(LRWALK_TEST_FILES)
    set(LRWALK_TEST_SOURCES "")
    foreach(name IN LISTS LRWALK_TEST_FILES)
      file(GLOB matched CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${name}_test.cpp)
      if(NOT matched)
        message(FATAL_ERROR "LRWALK_TEST_FILES: no tests/${name}_test.cpp")
      endif()
      list(APPEND LRWALK_TEST_SOURCES ${matched})
    endforeach()
    list(REMOVE_DUPLICATES LRWALK_TEST_SOURCES)
  endif()
  add_executable(lrwalk_tests ${LRWALK_TEST_SOURCES})
  target_link_libraries(lrwalk_tests PRIVATE ${LRWALK_MODULES} OpenMP::OpenMP_CXX GTest::gtest
                                             GTest::gtest_main)
  target_compile_definitions(lrwalk_tests PRIVATE LRWALK_BINARY="$<TARGET_FILE:lrwalk>"
                                                  LRWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # the tests of the command line run the lrwalk binary; `ninja lrwalk_tests` builds it too, unless
  # LRWALK_SANITIZE (scripts/test.sh builds only the test binary there and leaves those tests out)
  if(NOT LRWALK_SANITIZE)
    add_dependencies(lrwalk_tests lrwalk)
  endif()
  # The tests' own code is glue around the code they test, which is compiled as shipped: -O1 halves
  # the tests' build (scripts/test.sh builds them twice in CI) and costs ctest nothing measurable;
  # under the sanitizers (where the instrumented optimiser is slowest) -O0 more than halves it again.
  if(LRWALK_SANITIZE)
    target_compile_options(lrwalk_tests PRIVATE -O0)
  elseif(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(lrwalk_tests PRIVATE -O1)
  endif()
  gtest_discover_tests(lrwalk_tests DISCOVERY_TIMEOUT 60)

  # The layering is enforced by the build: one probe source includes a control header; it must
  # compile for a module that links control (trial) and fail for one that does not (model2d).
  foreach(probe IN ITEMS allowed forbidden)
    add_library(lrwalk_layering_${probe} OBJECT EXCLUDE_FROM_ALL tests/layering/includes_control.cpp)
  endforeach()
  target_link_libraries(lrwalk_layering_allowed PRIVATE lrwalk_trial)
  target_link_libraries(lrwalk_layering_forbidden PRIVATE lrwalk_model2d)
  add_test(NAME Layering.TrialMayIncludeControl
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target lrwalk_layering_allowed)
  add_test(NAME Layering.ModelCannotIncludeControl
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target lrwalk_layering_forbidden)
  set_tests_properties(Layering.ModelCannotIncludeControl PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(Layering.TrialMayIncludeControl Layering.ModelCannotIncludeControl
                       PROPERTIES RESOURCE_LOCK lrwalk_build_dir)

  # The installed package works on its own: install to a temporary prefix, run eval there.
  add_test(NAME Install.EvalRunsFromThePrefix
           COMMAND ${PROJECT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_BINARY_DIR}/install_test)
endif()

if(LRWALK_BUILD_BENCHMARKS)
  file(GLOB LRWALK_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/bench/*.cpp)
  add_executable(lrwalk_bench ${LRWALK_BENCH_SOURCES})
  target_link_libraries(lrwalk_bench PRIVATE ${LRWALK_MODULES} benchmark::benchmark)
  target_compile_definitions(lrwalk_bench PRIVATE LRWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
