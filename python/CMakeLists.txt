# The Python package `lrwalk` (docs/PYTHON.md): the extension module lrwalk._core (nanobind) over
# the same C++ library as the command line, plus the pure-Python layer in python/lrwalk/.
#
# In a build of the project the package is assembled in <build>/python/lrwalk (links to the .py
# files, _core built beside them, _core.pyi generated); scripts/setup.sh points the project's
# .venv there with a .pth file. Under scikit-build-core (`pip install .`, pyproject.toml) the same
# files are installed into the wheel.
#
# On when nanobind is found (PyPI, in the project's .venv: scripts/requirements.txt); OFF builds
# without it.
option(LRWALK_PYTHON "Build the Python module lrwalk when nanobind is found" ON)
set(LRWALK_HAVE_PYTHON OFF)
if(LRWALK_PYTHON)
  # prefer the project's .venv (scripts/setup.sh), unless a Python was given (scikit-build-core)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS "${PROJECT_SOURCE_DIR}/.venv/bin/python")
    set(Python_EXECUTABLE "${PROJECT_SOURCE_DIR}/.venv/bin/python")
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                    OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT
                    ERROR_QUIET RESULT_VARIABLE lrwalk_nanobind_rc)
    if(lrwalk_nanobind_rc EQUAL 0)
      find_package(nanobind CONFIG)
    endif()
  endif()
  if(nanobind_FOUND)
    set(LRWALK_HAVE_PYTHON ON)
  else()
    message(STATUS "lrwalk: nanobind not found (scripts/setup.sh installs it into .venv); "
                   "building without the Python module")
  endif()
endif()
message(STATUS "lrwalk: Python module ${LRWALK_HAVE_PYTHON}")
if(NOT LRWALK_HAVE_PYTHON)
  return()
endif()

set(LRWALK_PY_OUT "${CMAKE_CURRENT_BINARY_DIR}/lrwalk")
file(GLOB LRWALK_PY_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
nanobind_add_module(_core NB_STATIC ${LRWALK_PY_BINDINGS})
target_link_libraries(_core PRIVATE ${LRWALK_MODULES})
# nanobind is third-party: its headers are system headers to us, its sources build without our
# warnings
target_include_directories(_core SYSTEM PRIVATE "${nanobind_ROOT}/../include"
                           "${nanobind_ROOT}/../ext/robin_map/include")
target_compile_options(nanobind-static PRIVATE -w)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${LRWALK_PY_OUT}")

# the pure-Python files, linked beside the module (edits show at once; a new file re-runs CMake:
# CONFIGURE_DEPENDS)
file(GLOB LRWALK_PY_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/lrwalk
     ${CMAKE_CURRENT_SOURCE_DIR}/lrwalk/*.py ${CMAKE_CURRENT_SOURCE_DIR}/lrwalk/py.typed)
file(MAKE_DIRECTORY "${LRWALK_PY_OUT}")
# the data of a build of the project: links to the source tree's terrain presets and masks (a
# wheel carries copies, LRWALK_PYTHON_DATA below; lrwalk/__init__.py points the library at them,
# which finds no data beside the python executable: core/data_dir.hpp)
file(MAKE_DIRECTORY "${LRWALK_PY_OUT}/data")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/terrain" "${LRWALK_PY_OUT}/data/terrain" SYMBOLIC)
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/configs/masks" "${LRWALK_PY_OUT}/data/masks" SYMBOLIC)
foreach(f ${LRWALK_PY_FILES})
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/lrwalk/${f}" "${LRWALK_PY_OUT}/${f}" SYMBOLIC)
endforeach()

# type stubs of the extension module, generated from its signatures and docstrings
nanobind_add_stub(_core_stub MODULE lrwalk._core OUTPUT "${LRWALK_PY_OUT}/_core.pyi"
                  PYTHON_PATH "${CMAKE_CURRENT_BINARY_DIR}" DEPENDS _core)

install(TARGETS _core LIBRARY DESTINATION lrwalk)
install(FILES "${LRWALK_PY_OUT}/_core.pyi" DESTINATION lrwalk)

# the wheel carries the terrain presets and mask files (lrwalk/__init__.py points the library at
# them); a build of the project links them (above)
option(LRWALK_PYTHON_DATA "Install terrain presets and masks with the Python module (wheels)" OFF)
if(LRWALK_PYTHON_DATA)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/terrain/" DESTINATION lrwalk/data/terrain)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/configs/masks/" DESTINATION lrwalk/data/masks)
endif()
