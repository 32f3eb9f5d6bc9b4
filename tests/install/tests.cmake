# The installable library: the public API (unit), the public headers standing alone, and
# the installed tree used from an outside project (validation).

abreast_test(test_api unit ${CMAKE_CURRENT_LIST_DIR}/test_api.cpp DEPS abreast_api)

# The floating barge through the public API (run_simulation + write_simulation = the file of
# `abreast simulate`), on the database of the fixture `timedomain_databases`
# (tests/timedomain/tests.cmake, included after this file: its ABREAST_TD_DATABASES is this folder).
add_executable(test_api_floating ${CMAKE_CURRENT_LIST_DIR}/test_api_floating.cpp)
target_compile_options(test_api_floating PRIVATE ${ABREAST_WARNINGS})
target_include_directories(test_api_floating PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_compile_definitions(test_api_floating PRIVATE ABREAST_TD_DATABASES="${CMAKE_BINARY_DIR}/timedomain_databases"
  ABREAST_BINARY="$<TARGET_FILE:abreast>")
target_link_libraries(test_api_floating PRIVATE abreast_api GTest::gtest GTest::gtest_main)
add_dependencies(test_api_floating abreast)
gtest_discover_tests(test_api_floating PROPERTIES LABELS validation FIXTURES_REQUIRED timedomain_databases
  DISCOVERY_TIMEOUT 60)

# Each public header compiled alone, in a translation unit that includes it (twice: the
# include guard) and nothing else, with only include/ and Eigen on the include path: a
# header that needs anything from src/ or another library fails here. The fixture
# bad_header/abreast/leaky.hpp (includes "bem/solver.hpp") must fail the same way.
get_target_property(_abreast_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _abreast_eigen_include 0 _abreast_eigen_include)  # Debian: /usr/include/eigen3
file(GLOB _abreast_public_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/abreast/*.hpp)
function(abreast_header_alone_test test_name include_dir header_name)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/public_header_alone/${test_name}.cpp)
  file(WRITE ${tu} "#include \"abreast/${header_name}.hpp\"\n#include \"abreast/${header_name}.hpp\"\n"
                   "int main() { return 0; }\n")
  add_test(NAME ${test_name}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -Wall -Wextra -Werror -I${include_dir}
            -isystem ${_abreast_eigen_include} ${tu})
endfunction()
foreach(h ${_abreast_public_headers})
  get_filename_component(n ${h} NAME_WE)
  abreast_header_alone_test(public_header_alone.${n} ${CMAKE_CURRENT_SOURCE_DIR}/include ${n})
  set_tests_properties(public_header_alone.${n} PROPERTIES LABELS unit)
endforeach()
abreast_header_alone_test(public_header_alone.fixture_leaky_fails ${CMAKE_CURRENT_LIST_DIR}/bad_header leaky)
# Passes only on the compiler's own complaint (a failure for another reason is a failure).
set_tests_properties(public_header_alone.fixture_leaky_fails PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "bem/solver.hpp: No such file or directory")

# No public header includes a path outside abreast/, Eigen and the standard library; the
# fixture must be caught.
add_test(NAME public_headers_include_only_public_eigen_std
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/include -P ${CMAKE_CURRENT_LIST_DIR}/check_public_includes.cmake)
add_test(NAME public_headers_include_check_fixture_leaky_fails
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_LIST_DIR}/bad_header -P ${CMAKE_CURRENT_LIST_DIR}/check_public_includes.cmake)
set_tests_properties(public_headers_include_only_public_eigen_std PROPERTIES LABELS unit)
set_tests_properties(public_headers_include_check_fixture_leaky_fails PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "leaky.hpp: #include \"bem/solver.hpp")

# The installed tree from an outside project (install_test.cmake): install into
# build/install_test/prefix, build tests/install/outside_project against it with
# find_package, compare its numbers with the installed command's on the two barges.
add_test(NAME install_and_use_from_outside_project
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DCXX=${CMAKE_CXX_COMPILER} -DLIBDIR=${CMAKE_INSTALL_LIBDIR} "-DGENERATOR=${CMAKE_GENERATOR}" "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
          -DOPENBLAS_OPENMP_DIR=${ABREAST_OPENBLAS_OPENMP_DIR}
          -P ${CMAKE_CURRENT_LIST_DIR}/install_test.cmake)
# Uses the install tree under build/, which one test at a time may rebuild.
set_tests_properties(install_and_use_from_outside_project PROPERTIES LABELS validation
  RESOURCE_LOCK abreast_install_tree TIMEOUT 600)

# The example of docs/library.md compiles against the public headers alone.
add_test(NAME library_doc_example_compiles
  COMMAND ${CMAKE_COMMAND} -DDOC=${CMAKE_CURRENT_SOURCE_DIR}/docs/library.md -DOUT=${CMAKE_CURRENT_BINARY_DIR}
          -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE=${CMAKE_CURRENT_SOURCE_DIR}/include -DEIGEN=${_abreast_eigen_include}
          -P ${CMAKE_CURRENT_LIST_DIR}/compile_doc_example.cmake)
set_tests_properties(library_doc_example_compiles PROPERTIES LABELS unit)
