find_package(GTest REQUIRED)

# GoogleTest main that brings MPI up and down around the tests (LAMMPS needs MPI_Init).
add_library(pyrocrack_gtest_mpi_main STATIC main_mpi.cpp)
target_link_libraries(pyrocrack_gtest_mpi_main PUBLIC GTest::gmock MPI::MPI_CXX)

# Tests of the LAMMPS-free physics headers in src/ (pyrocrack_*.h): no LAMMPS at all.
function(pyrocrack_physics_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  add_test(NAME physics.${name} COMMAND ${name})
endfunction()

# Tests that create LAMMPS instances through the C++ API and load the plugin (none to load when
# the styles are compiled into LAMMPS: PYROCRACK_PLUGIN is empty).
if(TARGET pyrocrackplugin)
  set(pyrocrack_plugin_file $<TARGET_FILE:pyrocrackplugin>)
else()
  set(pyrocrack_plugin_file "")
endif()
function(pyrocrack_lammps_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${LAMMPS_SOURCE_DIR}/unittest)
  target_compile_definitions(${name} PRIVATE ${LAMMPS_SIZES_DEFINITION}
    PYROCRACK_PLUGIN="${pyrocrack_plugin_file}"
    PYROCRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE lammps pyrocrack_gtest_mpi_main)
  pyrocrack_needs_lammps(${name})
  set(workdir ${CMAKE_CURRENT_BINARY_DIR}/rundirs/${name})
  file(MAKE_DIRECTORY ${workdir})
  add_test(NAME lammps.${name} COMMAND ${name} WORKING_DIRECTORY ${workdir})
endfunction()

# Tests that run decks with build/bin/lmp under mpirun at several rank counts (Python drivers).
function(pyrocrack_mpi_test name script)
  set(workdir ${CMAKE_CURRENT_BINARY_DIR}/rundirs/mpi.${name})
  file(MAKE_DIRECTORY ${workdir})
  add_test(NAME mpi.${name}
    COMMAND ${PYROCRACK_PYTHON} -m pytest -q -s -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
    WORKING_DIRECTORY ${workdir})
  set_tests_properties(mpi.${name} PROPERTIES
    ENVIRONMENT "PYROCRACK_LMP=${CMAKE_BINARY_DIR}/bin/lmp;PYROCRACK_MPIEXEC=${MPIEXEC_EXECUTABLE};PYTHONPATH=${PROJECT_SOURCE_DIR}/tools:${PROJECT_SOURCE_DIR}/tools/tests:${CMAKE_CURRENT_SOURCE_DIR}"
    PROCESSORS 2)
endfunction()

# The plugin loader refuses plugins that claim another LAMMPS version or integer sizes.
if(TARGET pyrocrackplugin)
  pyrocrack_module(pyrocrackplugin_wrong_version SOURCES ${PROJECT_SOURCE_DIR}/src/pyrocrackplugin.cpp
    DEFINITIONS PYROCRACK_BUILT_FOR_VERSION="1 Jan 2000")
  pyrocrack_module(pyrocrackplugin_bigbig SOURCES ${PROJECT_SOURCE_DIR}/src/pyrocrackplugin.cpp
    SIZES LAMMPS_BIGBIG)
  set_target_properties(pyrocrackplugin_wrong_version pyrocrackplugin_bigbig PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mismatched)

  pyrocrack_lammps_test(test_plugin test_plugin.cpp)
  target_compile_definitions(test_plugin PRIVATE
    WRONG_VERSION_PLUGIN="$<TARGET_FILE:pyrocrackplugin_wrong_version>"
    BIGBIG_PLUGIN="$<TARGET_FILE:pyrocrackplugin_bigbig>")
  target_include_directories(test_plugin PRIVATE ${LAMMPS_SOURCE_DIR}/src/PLUGIN)
  add_dependencies(test_plugin pyrocrackplugin_wrong_version pyrocrackplugin_bigbig)
endif()

file(GLOB test_cmake_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${test_cmake_parts})
  include(${part})
endforeach()

# The style pages (docs/*.rst, LAMMPS's doc format) render with Sphinx without a single warning.
# A fresh environment (-E -a) every time, so that warnings of unchanged pages are not skipped.
# :doc: links to LAMMPS's pages must exist in the LAMMPS tree's doc/src (docs/conf.py).
set(pyrocrack_docs_check
  "import importlib.util, sys; importlib.util.find_spec('sphinx') or sys.exit('docs.sphinx: Sphinx is not importable by ${PYROCRACK_PYTHON}; install the Debian package python3-sphinx (cmake/install-deps.sh does)'); from sphinx.cmd.build import main; sys.exit(main(sys.argv[1:]))")
add_test(NAME docs.sphinx
  COMMAND ${PYROCRACK_PYTHON} -c "${pyrocrack_docs_check}"
          -W --keep-going -E -a -q -b html ${PROJECT_SOURCE_DIR}/docs ${CMAKE_BINARY_DIR}/docs-html)
if(EXISTS ${LAMMPS_SOURCE_DIR}/doc/src)
  set_tests_properties(docs.sphinx PROPERTIES
    ENVIRONMENT "PYROCRACK_LAMMPS_DOC_DIR=${LAMMPS_SOURCE_DIR}/doc/src")
endif()

# valgrind memcheck on the deck with all three styles: no error from the package (valgrind is on
# every machine of this project; the test is labelled so that `ctest -LE memcheck` skips it)
find_program(PYROCRACK_VALGRIND valgrind)
if(PYROCRACK_VALGRIND AND NOT PYROCRACK_SANITIZE)    # valgrind and ASan exclude each other
  if(PYROCRACK_COMPILED_IN)
    set(memcheck_plugin_dir none)
  else()
    set(memcheck_plugin_dir ${PYROCRACK_PLUGIN_DIR})
  endif()
  add_test(NAME memcheck.styles
    COMMAND ${PYROCRACK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/memcheck/test_memcheck.py
            ${LAMMPS_BINARY} ${memcheck_plugin_dir} ${PROJECT_SOURCE_DIR}/examples/notched/in.notched)
  set_tests_properties(memcheck.styles PROPERTIES LABELS memcheck TIMEOUT 600)
elseif(NOT PYROCRACK_VALGRIND)
  message(WARNING "valgrind not found: the memcheck.styles test is not defined")
endif()

pyrocrack_label_compiled_tests()

# The C++ sources in LAMMPS's format (.clang-format at the top is LAMMPS's src/.clang-format):
# clang-format would change nothing, and no line is over 100 columns
find_program(PYROCRACK_CLANG_FORMAT clang-format)
file(GLOB pyrocrack_cxx_sources ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.h
     ${PROJECT_SOURCE_DIR}/unittest/*.cpp ${PROJECT_SOURCE_DIR}/unittest/*.h)
if(PYROCRACK_CLANG_FORMAT)
  add_test(NAME style.clang_format
    COMMAND ${PYROCRACK_CLANG_FORMAT} --style=file --dry-run -Werror ${pyrocrack_cxx_sources}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
  add_test(NAME style.clang_format
    COMMAND ${CMAKE_COMMAND} -E echo "style.clang_format: clang-format not found; install the Debian package clang-format (cmake/install-deps.sh does)")
  set_tests_properties(style.clang_format PROPERTIES WILL_FAIL TRUE)
endif()
