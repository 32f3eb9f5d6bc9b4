# The `abreast` Python package (docs/python.md): the pybind11 extension `_abreast`
# (python/src/*.cpp) and the pure-Python layer (python/abreast/*.py), assembled in
# ${CMAKE_BINARY_DIR}/python/abreast so that `PYTHONPATH=build/python /usr/bin/python3 -c
# "import abreast"` works from the build tree, installed into
# ${ABREAST_PYTHON_INSTALL_DIR}/abreast, and tested by python/tests/test_*.py (pytest, one
# ctest entry per file).
#
# Python is Debian's /usr/bin/python3 (which sees python3-numpy, -xarray, -netcdf4, -pytest),
# not the first python3 on PATH (a bare pyenv on the project's machines): set
# -DPython_EXECUTABLE=... to choose another. ABREAST_BUILD_PYTHON defaults to ON when
# pybind11 (Debian's pybind11-dev) and the Python headers (python3-dev) are found.

if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python_FOUND AND pybind11_FOUND)
  set(_abreast_python_default ON)
else()
  set(_abreast_python_default OFF)
endif()
option(ABREAST_BUILD_PYTHON "Build the abreast Python module (pybind11)" ${_abreast_python_default})

if(NOT ABREAST_BUILD_PYTHON)
  if(NOT _abreast_python_default)
    message(STATUS "Python module: off (needs pybind11-dev and python3-dev: scripts/setup.sh installs them)")
  endif()
  return()
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "ABREAST_BUILD_PYTHON=ON but Python ${Python_EXECUTABLE} or pybind11 was not found "
                      "(apt-get install pybind11-dev python3-dev, or bash scripts/setup.sh)")
endif()
message(STATUS "Python module: ${Python_EXECUTABLE} (Python ${Python_VERSION}), pybind11 ${pybind11_VERSION}")

# Debian's site.py puts PREFIX/lib/python3.X/dist-packages on sys.path for PREFIX=/usr/local
# (and both lib/python3/dist-packages and lib/python3.X/dist-packages for /usr), so the
# version-specific folder is found for either prefix; the extension is built for this
# Python's ABI (cpython-3X) anyway.
set(ABREAST_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the abreast package, relative to the prefix")

set(ABREAST_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python)
set(_abreast_pkg ${ABREAST_PYTHON_BUILD_DIR}/abreast)

file(GLOB _abreast_python_cpp CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/src/*.cpp)
pybind11_add_module(_abreast ${_abreast_python_cpp})
target_compile_options(_abreast PRIVATE ${ABREAST_WARNINGS})
target_link_libraries(_abreast PRIVATE abreast_lib)
set_target_properties(_abreast PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${_abreast_pkg}
  # The extension finds OpenBLAS's OpenMP build as the CLI does (CMAKE_BUILD_RPATH above).
  INSTALL_RPATH "${CMAKE_INSTALL_RPATH}")

# The pure-Python files, copied next to the extension at build time (so an edit is picked
# up by the next build, and the build tree's package is complete).
file(GLOB _abreast_python_py CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/abreast/*.py)
set(_abreast_python_copies)
foreach(f ${_abreast_python_py})
  get_filename_component(_name ${f} NAME)
  add_custom_command(OUTPUT ${_abreast_pkg}/${_name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${_abreast_pkg}/${_name}
    DEPENDS ${f} COMMENT "Python: abreast/${_name}")
  list(APPEND _abreast_python_copies ${_abreast_pkg}/${_name})
endforeach()
add_custom_target(abreast_python_files ALL DEPENDS ${_abreast_python_copies})
add_dependencies(_abreast abreast_python_files)

install(TARGETS _abreast LIBRARY DESTINATION ${ABREAST_PYTHON_INSTALL_DIR}/abreast)
install(FILES ${_abreast_python_py} DESTINATION ${ABREAST_PYTHON_INSTALL_DIR}/abreast)

# pytest, one ctest entry per test file (label from the file: test_*_validation.py ->
# validation, others unit). pytest's exit code is ctest's verdict: 0 passes; 5 (no tests
# collected) fails like any other non-zero code, so an emptied or mis-named file shows.
if(ABREAST_BUILD_TESTS)
  file(GLOB _abreast_pytests CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/tests/test_*.py)
  foreach(t ${_abreast_pytests})
    get_filename_component(_stem ${t} NAME_WE)
    if(_stem MATCHES "_validation$")
      set(_label validation)
    else()
      set(_label unit)
    endif()
    add_test(NAME python.${_stem}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python.${_stem} PROPERTIES
      LABELS ${_label}
      ENVIRONMENT "PYTHONPATH=${ABREAST_PYTHON_BUILD_DIR};ABREAST_BINARY=$<TARGET_FILE:abreast>;ABREAST_SOURCE_DIR=${CMAKE_SOURCE_DIR};ABREAST_BUILD_DIR=${CMAKE_BINARY_DIR};ABREAST_PYTHON_INSTALL_DIR=${ABREAST_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1")
    if(_stem STREQUAL "test_install")
      # `cmake --install` of this build tree writes build/install_manifest.txt, as the C++
      # install test does: one at a time under ctest -j.
      set_tests_properties(python.${_stem} PROPERTIES RESOURCE_LOCK abreast_install_tree)
    elseif(_stem STREQUAL "test_simulate_floating_validation")
      # Floats a barge on the database the time-domain fixture writes (tests/timedomain/tests.cmake).
      set_tests_properties(python.${_stem} PROPERTIES FIXTURES_REQUIRED timedomain_databases)
    endif()
  endforeach()
endif()
