# LAMMPS's own force-style testers (unittest/force-styles of the LAMMPS tree built against) run
# this package's yaml files (unittest/force-styles/*.yaml): forces, energies and stress against
# a stored reference with newton on and off, after restart and data files, single() against
# compute(), forces against fix numdiff, extract(); for fix styles positions and velocities
# after continued, restarted and rmass runs. The molecular inputs (in.fourmol, data.fourmol,
# coeffs.fourmol) are LAMMPS's. Regenerate a reference after a deliberate change of the law with
# `build/unittest/test_bond_style <yaml> -u` (README, "LAMMPS's force-style tests").
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBYAML REQUIRED IMPORTED_TARGET yaml-0.1)

set(lammps_unittest_dir ${LAMMPS_SOURCE_DIR}/unittest)
set(lammps_force_tests_dir ${lammps_unittest_dir}/force-styles)
foreach(need test_bond_style.cpp test_fix_timestep.cpp test_main.cpp tests/in.fourmol)
  if(NOT EXISTS ${lammps_force_tests_dir}/${need})
    message(FATAL_ERROR "The LAMMPS tree ${LAMMPS_SOURCE_DIR} lacks unittest/force-styles/${need}")
  endif()
endforeach()
# the yaml writer and the error statistics sit in unittest/ (4 Jul 2026) or in
# unittest/force-styles/ (4 Feb 2025)
set(lammps_style_test_sources ${lammps_force_tests_dir}/test_config_reader.cpp
                              ${lammps_force_tests_dir}/test_main.cpp)
foreach(source yaml_writer.cpp error_stats.cpp)
  find_file(found_${source} ${source} PATHS ${lammps_unittest_dir} ${lammps_force_tests_dir}
            NO_DEFAULT_PATH NO_CACHE REQUIRED)
  list(APPEND lammps_style_test_sources ${found_${source}})
endforeach()
# the fix-timestep references were made with the force field of coeffs.fourmol, which the
# tester reads through the yaml key input_coeffs (4 Jul 2026); an older tester does not know it
file(STRINGS ${lammps_force_tests_dir}/test_fix_timestep.cpp reads_input_coeffs REGEX "input_coeffs")
if(NOT reads_input_coeffs)
  message(STATUS "LAMMPS ${LAMMPS_VERSION_STRING}: its test_fix_timestep predates input_coeffs; "
    "the fix-timestep yaml tests are not defined (the bond-style ones are)")
endif()

add_library(lammps_style_tests STATIC ${lammps_style_test_sources})
target_compile_definitions(lammps_style_tests PRIVATE TEST_INPUT_FOLDER=${lammps_force_tests_dir}/tests)
target_compile_definitions(lammps_style_tests PUBLIC ${LAMMPS_SIZES_DEFINITION})
target_include_directories(lammps_style_tests PUBLIC ${lammps_unittest_dir} ${lammps_force_tests_dir})
target_link_libraries(lammps_style_tests PUBLIC GTest::gmock PkgConfig::LIBYAML lammps)

foreach(tester test_bond_style test_fix_timestep)
  add_executable(${tester} ${lammps_force_tests_dir}/${tester}.cpp)
  target_link_libraries(${tester} PRIVATE lammps_style_tests)
  pyrocrack_needs_lammps(${tester})
endforeach()

# the plugin build gives the testers the styles through LAMMPS_PLUGIN_PATH (every LAMMPS
# instance, and every `clear`, auto-loads the plugin); the compiled-in LAMMPS has them built in
file(GLOB style_yaml_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/force-styles/*.yaml)
foreach(yaml ${style_yaml_files})
  get_filename_component(name ${yaml} NAME_WE)
  if(name MATCHES "^bond-")
    set(tester test_bond_style)
  elseif(name MATCHES "^fix-timestep-")
    if(NOT reads_input_coeffs)
      continue()
    endif()
    set(tester test_fix_timestep)
  else()
    message(FATAL_ERROR "${yaml}: a force-style yaml file is named bond-*.yaml or fix-timestep-*.yaml")
  endif()
  set(workdir ${CMAKE_CURRENT_BINARY_DIR}/rundirs/styles.${name})
  file(MAKE_DIRECTORY ${workdir})
  add_test(NAME styles.${name} COMMAND ${tester} ${yaml} WORKING_DIRECTORY ${workdir})
  set_tests_properties(styles.${name} PROPERTIES
    ENVIRONMENT "LAMMPS_PLUGIN_PATH=${PYROCRACK_PLUGIN_DIR};${PYROCRACK_TEST_ENVIRONMENT}")
endforeach()

# the stored bond reference against an independent calculation from data.fourmol
add_test(NAME styles.reference
  COMMAND ${PYROCRACK_PYTHON} -m pytest -q -p no:cacheprovider
          ${CMAKE_CURRENT_SOURCE_DIR}/force-styles/test_bond_reference.py
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(styles.reference PROPERTIES
  ENVIRONMENT "PYROCRACK_FOURMOL_DATA=${lammps_force_tests_dir}/tests/data.fourmol")
