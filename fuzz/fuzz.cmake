# Fuzz targets of the input parsers (docs/sanitizers_fuzzing.md), one per parser; each
# fuzz/fuzz_<name>.cpp defines LLVMFuzzerTestOneInput and has its seed corpus in
# fuzz/corpus/<name>/.
#  - ABREAST_FUZZ (cmake/sanitize.cmake; `make fuzz`, clang++): fuzz_<name> libFuzzer
#    executables, the libraries they use instrumented.
#  - otherwise, with the tests: fuzz_replay_<name>, the same source with a main() that feeds
#    it every file of its corpus (fuzz/replay_main.cpp), registered as ctest
#    fuzz_replay_<name> (label unit), so the corpus and each finding stay regression tests.
set(ABREAST_FUZZ_MESH_TARGETS gdf nemoh stl msh vtk)
set(ABREAST_FUZZ_IO_TARGETS frequency_case scenario wamit)

if(ABREAST_FUZZ)
  # The io parsers need these sources of src/io (the scenario's force elements parse through
  # the registry in force_yaml*.cpp), not the whole of abreast_io with its BEM, hydro and
  # Green-function dependencies: compiling only these keeps `make fuzz` short.
  file(GLOB _fuzz_force_yaml CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/force_yaml*.cpp)
  add_library(abreast_fuzz_io STATIC ${_fuzz_force_yaml}
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/frequency_case.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/scenario_yaml.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/scenario_floating.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/scenario_mooring.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/scenario_fatigue.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/scenario_rated.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/scenario_arms.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/scenario_relative.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/loading_yaml.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/stability_case.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/yaml_util.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/wamit.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/dataset.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/netcdf_file.cpp)
  target_include_directories(abreast_fuzz_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(abreast_fuzz_io PRIVATE ${ABREAST_WARNINGS})
  target_link_libraries(abreast_fuzz_io PUBLIC abreast_post abreast_mbd abreast_mooring abreast_timedomain abreast_stability abreast_mesh
    abreast_waves abreast_core yaml-cpp PkgConfig::NETCDF
    Eigen3::Eigen fmt::fmt)
  set(_fuzz_lib_mesh abreast_mesh)
  set(_fuzz_lib_io abreast_fuzz_io)
  add_custom_target(fuzz_all)
elseif(ABREAST_BUILD_TESTS)
  set(_fuzz_lib_mesh abreast_mesh)
  set(_fuzz_lib_io abreast_io)
  # Writes the generated mesh seeds (fuzz/make_corpus.cpp); built only on request.
  add_executable(fuzz_make_corpus EXCLUDE_FROM_ALL ${CMAKE_CURRENT_LIST_DIR}/make_corpus.cpp)
  target_compile_options(fuzz_make_corpus PRIVATE ${ABREAST_WARNINGS})
  target_link_libraries(fuzz_make_corpus PRIVATE abreast_mesh)
else()
  return()
endif()

foreach(t ${ABREAST_FUZZ_MESH_TARGETS} ${ABREAST_FUZZ_IO_TARGETS})
  if(t IN_LIST ABREAST_FUZZ_MESH_TARGETS)
    set(_lib ${_fuzz_lib_mesh})
  else()
    set(_lib ${_fuzz_lib_io})
  endif()
  if(ABREAST_FUZZ)
    set(_exe fuzz_${t})
    add_executable(${_exe} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${t}.cpp)
    target_link_options(${_exe} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_all ${_exe})
  else()
    set(_exe fuzz_replay_${t})
    add_executable(${_exe} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${t}.cpp ${CMAKE_CURRENT_LIST_DIR}/replay_main.cpp)
    add_test(NAME ${_exe} COMMAND ${_exe} ${CMAKE_CURRENT_LIST_DIR}/corpus/${t})
    set_tests_properties(${_exe} PROPERTIES LABELS unit)
  endif()
  target_compile_options(${_exe} PRIVATE ${ABREAST_WARNINGS})
  target_include_directories(${_exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(${_exe} PRIVATE ${_lib})
endforeach()
