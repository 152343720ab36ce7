include(Catch)

add_library(terramech_test_main OBJECT test_main.cpp)
target_link_libraries(terramech_test_main PUBLIC Catch2::Catch2)

set(TERRAMECH_TESTS
  test_quantity
  test_soil_file
  test_vehicle_file
  test_provenance
  test_pressure_sinkage
  test_bearing_capacity
  test_bulldozing
  test_thrust
  test_rigid_wheel
  test_track
  test_foot
  test_shipped_data
  test_vehicle_performance
  test_soil_database
  test_soil_schema
  test_rocks
  test_maneuverability
  test_wong_reece
  test_verdicts
  test_bulldozing_onset
  test_wheel_tests
  test_file_io
  test_fbm
  test_terrain_features
  test_absolute_orientation
  test_lateral_force
  test_drive
  test_drive_phases
  test_motor
  test_route
  test_uncertainty
  test_dimensioning
  test_raster_io
  test_hillshade
  test_test_data_wheel
  test_fit
  test_slip_sinkage
  test_json
  test_catalog
  test_docs_examples
  test_plots
)
# A test name that begins with '-' reads as a Catch2 option under ctest (a case named "-o x" ran
# every test and wrote its report to a file named "x"); one with ';' is split by
# catch_discover_tests. Neither is allowed.
file(GLOB terramech_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS terramech_test_sources)
  file(STRINGS ${source} bad_names REGEX "TEST_CASE\\(\"(-|[^\"]*\\;)")
  if(bad_names)
    message(FATAL_ERROR "${source}: a TEST_CASE name begins with '-' or contains ';': ${bad_names}")
  endif()
endforeach()

foreach(name IN LISTS TERRAMECH_TESTS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE terramech::terramech terramech_test_main terramech_warnings)
  target_compile_definitions(${name} PRIVATE
    TERRAMECH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests)
endforeach()
# The traverse's phases are tested through their internal header (lib/src/traverse/).
target_include_directories(test_drive_phases PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
# Reads the shipped vehicle files with yaml-cpp directly, apart from the loader.
target_link_libraries(test_provenance PRIVATE ${TERRAMECH_YAML_CPP_LINK})
# The raster tests write and inspect files with GDAL directly too.
target_link_libraries(test_raster_io PRIVATE GDAL::GDAL)
# ... and test the ESRI ASCII reader that does without GDAL through its internal header.
target_include_directories(test_raster_io PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)

if(TERRAMECH_BUILD_CLI)
  foreach(name IN ITEMS test_cli_calculators test_cli_errors test_cli_report test_cli_soil test_cli_mfp
      test_cli_compare test_cli_terrain test_cli_file_safety test_bad_input test_cli_soil_atomicity
      test_synthesis test_sweep test_cli_terrain_generate test_cli_drive test_cli_test_data
      test_cli_fit test_cli_outputs test_cli_what_if test_cli_startup test_cli_help
      test_cli_hostile_files test_cli_messages test_one_answer test_cli_truth test_cli_route
      test_cli_gis test_cli_vehicles test_campaign)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE terramech::terramech terramech_test_main
      terramech_warnings)
    target_compile_definitions(${name} PRIVATE
      TERRAMECH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      TERRAMECH_CLI="$<TARGET_FILE:terramech_cli>")
    add_dependencies(${name} terramech_cli)
    catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests)
  endforeach()
  # Writes its GeoTIFF inputs and reads the outputs with GDAL directly.
  target_link_libraries(test_cli_gis PRIVATE GDAL::GDAL)
endif()

# No two areas of the library include each other.
add_test(NAME library_layering
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
    ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
# The soil schema's keys are written in one table (lib/src/soil/soil_schema.cpp).
add_test(NAME soil_schema_one_table
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
    ${CMAKE_CURRENT_SOURCE_DIR}/check_soil_schema.cmake)
# No two files of the library or of the tool define one name in their anonymous namespaces, as
# their unity batches (TERRAMECH_UNITY_BUILD) would join them.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME unity_names_unique
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_unity_names.py
      ${PROJECT_SOURCE_DIR})
  add_test(NAME unity_names_self_test
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_unity_names.py --self-test)
endif()

# The man page and the bash completion the build writes beside the tool (not without help2man,
# when the man page is skipped: cli/CMakeLists.txt).
if(TERRAMECH_BUILD_CLI AND TERRAMECH_MAN_PAGE)
  add_executable(test_cli_man_completion test_cli_man_completion.cpp)
  target_link_libraries(test_cli_man_completion PRIVATE terramech::terramech terramech_test_main
    terramech_warnings)
  target_compile_definitions(test_cli_man_completion PRIVATE
    TERRAMECH_CLI="$<TARGET_FILE:terramech_cli>"
    TERRAMECH_MAN_PAGE="${TERRAMECH_MAN_PAGE}"
    TERRAMECH_BASH_COMPLETION="${TERRAMECH_BASH_COMPLETION}")
  add_dependencies(test_cli_man_completion terramech_docs)
  catch_discover_tests(test_cli_man_completion TEST_PREFIX "test_cli_man_completion: ")
endif()

# find_package(terramech) from an installed tree (not under sanitizers: the consumer is built
# without them).
if(TERRAMECH_INSTALL AND NOT TERRAMECH_SANITIZE)
  add_test(NAME package_find_package
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)
endif()

# The HTML report in a real browser (headless Chromium, from Debian's chromium package).
if(TERRAMECH_BUILD_CLI AND NOT TERRAMECH_SANITIZE)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME html_report_in_chromium
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_html_report.py
      $<TARGET_FILE:terramech_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
  add_test(NAME synth_html_in_chromium
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_html_report.py
      $<TARGET_FILE:terramech_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser synth)
  add_test(NAME terrain_html_in_chromium
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_terrain_html.py
      $<TARGET_FILE:terramech_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
  add_test(NAME view3d_in_chromium
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_view3d.py
      $<TARGET_FILE:terramech_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
  # One at a time: they share the browser/ work directory, and two headless Chromiums at once on
  # two cores under a parallel ctest once timed out a page (terrain_html_in_chromium).
  set_tests_properties(html_report_in_chromium synth_html_in_chromium terrain_html_in_chromium
    view3d_in_chromium PROPERTIES TIMEOUT 300 RESOURCE_LOCK chromium_browser_dir)
endif()
