add_library(terramech
  src/app/document.cpp
  src/app/drive.cpp
  src/app/face.cpp
  src/app/fit.cpp
  src/app/fields.cpp
  src/app/campaign.cpp
  src/app/compare.cpp
  src/app/inputs.cpp
  src/app/mfp.cpp
  src/app/report.cpp
  src/app/route.cpp
  src/app/run_files.cpp
  src/app/site.cpp
  src/app/terrain_info.cpp
  src/app/terrain_stats.cpp
  src/app/traversability.cpp
  src/app/warnings.cpp
  src/catalog/catalog.cpp
  src/io/atomic_file.cpp
  src/io/failpoint.cpp
  src/io/format.cpp
  src/io/text_table.cpp
  src/io/base64.cpp
  src/io/scene_view.cpp
  src/io/id.cpp
  src/io/input_file.cpp
  src/soil/database_journal.cpp
  src/soil/directory_lock.cpp
  src/io/json.cpp
  src/models/lateral_force.cpp
  src/vehicle/motor.cpp
  src/io/message.cpp
  src/io/nearest.cpp
  src/report/report_build.cpp
  src/rocks/mfp_document.cpp
  src/rocks/rock_site.cpp
  src/rocks/rocks.cpp
  src/report/report_csv.cpp
  src/report/report_document.cpp
  src/report/report_html.cpp
  src/report/report_json.cpp
  src/report/report_uncertainty.cpp
  src/report/report_dimensioning.cpp
  src/numerics/sampling.cpp
  src/io/html_page.cpp
  src/io/svg_plot.cpp
  src/io/palette.cpp
  src/io/svg_region.cpp
  src/terrain/raster_io.cpp
  src/terrain/gdal_loader.cpp
  src/terrain/pgm.cpp
  src/terrain/esri_ascii.cpp
  src/performance/evaluation_document.cpp
  src/performance/vehicle_evaluation.cpp
  src/performance/vehicle_performance.cpp
  src/performance/vehicle_wong_reece.cpp
  src/performance/verdict.cpp
  src/validation/compare.cpp
  src/validation/compare_document.cpp
  src/validation/fit.cpp
  src/validation/fit_document.cpp
  src/validation/fit_soil_file.cpp
  src/soil/soil_parameters.cpp
  src/soil/soil_schema.cpp
  src/soil/soil_json.cpp
  src/soil/soil_text.cpp
  src/io/wheel_tests.cpp
  src/models/wheel_table.cpp
  src/models/test_data_wheel.cpp
  src/numerics/pchip.cpp
  src/numerics/large_allocator.cpp
  src/units/quantity.cpp
  src/soil/soil_database.cpp
  src/performance/maneuverability.cpp
  src/performance/vehicle_mfp.cpp
  src/synthesis/design_metrics.cpp
  src/synthesis/study.cpp
  src/synthesis/synthesis.cpp
  src/synthesis/synthesis_report.cpp
  src/synthesis/sweep.cpp
  src/synthesis/sweep_document.cpp
  src/soil/soil_file.cpp
  src/vehicle/wheel_layout.cpp
  src/models/wong_reece.cpp
  src/models/curve_document.cpp
  src/models/calculator_document.cpp
  src/io/yaml_edit.cpp
  src/vehicle/vehicle_file.cpp
  src/vehicle/vehicle_json.cpp
  src/vehicle/provenance.cpp
  src/io/yaml_checks.cpp
  src/io/yaml_fields.cpp
  src/io/spec_parameters.cpp
  src/terrain/craters.cpp
  src/terrain/fbm.cpp
  src/terrain/feature_csv.cpp
  src/terrain/rock_field.cpp
  src/terrain/site.cpp
  src/terrain/soil_rules.cpp
  src/terrain/terrain_stats.cpp
  src/terrain/terrain_stats_document.cpp
  src/terrain/render_page.cpp
  src/terrain/hillshade.cpp
  src/terrain/traversability.cpp
  src/terrain/traversability_document.cpp
  src/traverse/absolute_orientation.cpp
  src/traverse/dimensioning.cpp
  src/traverse/dimensioning_document.cpp
  src/traverse/drive.cpp
  src/traverse/drive_page.cpp
  src/traverse/drive_phases.cpp
  src/traverse/pass_map.cpp
  src/traverse/slip_wheels.cpp
  src/traverse/side_slip.cpp
  src/traverse/wheel_placement.cpp
  src/route/cost_table.cpp
  src/route/route.cpp
  src/route/route_document.cpp
  src/terrain/spectral_field.cpp
  src/terrain/scene_terrain.cpp
)
# three.js and its orbit controls (Debian's libjs-three), inlined into the 3-D views.
find_file(TERRAMECH_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
  REQUIRED)
find_file(TERRAMECH_ORBIT_CONTROLS_JS OrbitControls.js
  PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH REQUIRED)
set(terramech_embedded ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_js.cpp)
add_custom_command(OUTPUT ${terramech_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${terramech_embedded}
    "-DNAMES=three_js\;orbit_controls_js"
    "-DFILES=${TERRAMECH_THREE_JS}\;${TERRAMECH_ORBIT_CONTROLS_JS}"
    -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake ${TERRAMECH_THREE_JS}
    ${TERRAMECH_ORBIT_CONTROLS_JS}
  COMMENT "Embedding three.js for the 3-D views")
target_sources(terramech PRIVATE ${terramech_embedded})
add_library(terramech::terramech ALIAS terramech)
if(TERRAMECH_UNITY_BUILD)
  set_target_properties(terramech PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
  # GCC 12 at -O3 reports false -Warray-bounds (the first emplace_back into nlohmann's
  # ordered_map) and -Wfree-nonheap-object (a std::vector's delete) once these two are inlined
  # beside their batch's neighbours; they compile on their own, where it does not.
  set_source_files_properties(src/models/curve_document.cpp src/validation/fit.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  # The numerical kernels compile on their own, as before: inside a batch GCC inlines less into
  # them (its inlining budget is per translation unit), which cost the Bekker drive and the
  # wheel-count sweep 2 to 3 % in bench/. The batches are the documents, files, tables and
  # commands around them, where the compile time is.
  set_source_files_properties(
    src/numerics/pchip.cpp src/numerics/sampling.cpp
    src/models/lateral_force.cpp src/models/test_data_wheel.cpp src/models/wheel_table.cpp
    src/models/wong_reece.cpp
    src/performance/maneuverability.cpp src/performance/vehicle_evaluation.cpp
    src/performance/vehicle_mfp.cpp src/performance/vehicle_performance.cpp
    src/performance/vehicle_wong_reece.cpp src/performance/verdict.cpp
    src/traverse/absolute_orientation.cpp src/traverse/dimensioning.cpp src/traverse/drive.cpp
    src/traverse/drive_phases.cpp src/traverse/pass_map.cpp src/traverse/side_slip.cpp
    src/traverse/slip_wheels.cpp src/traverse/wheel_placement.cpp
    src/route/cost_table.cpp src/route/route.cpp
    src/synthesis/design_metrics.cpp src/synthesis/sweep.cpp src/synthesis/synthesis.cpp
    src/terrain/craters.cpp src/terrain/fbm.cpp src/terrain/hillshade.cpp
    src/terrain/rock_field.cpp src/terrain/spectral_field.cpp src/terrain/terrain_stats.cpp
    src/terrain/traversability.cpp
    src/rocks/rocks.cpp src/vehicle/motor.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
target_compile_features(terramech PUBLIC cxx_std_20)
set_target_properties(terramech PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME terramech)
# The one version (project(VERSION ...)) as a header: terramech/version.hpp.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/terramech/version.hpp @ONLY)
target_include_directories(terramech PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(terramech PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${FFTW3_INCLUDE_DIR}
  $<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(terramech
  PUBLIC Boost::headers nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:fmt::fmt-header-only> ${TERRAMECH_YAML_CPP_LINK} ${NLOPT_LIBRARY} Threads::Threads $<BUILD_INTERFACE:Eigen3::Eigen> ${FFTW3_LIBRARY}
    ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:terramech_warnings>)

# The catalog's directories: the project's soils/ and vehicles/, else the installed ones.
include(GNUInstallDirs)
set_source_files_properties(src/catalog/catalog.cpp PROPERTIES COMPILE_DEFINITIONS
  "TERRAMECH_PROJECT_SOIL_DIR=\"${PROJECT_SOURCE_DIR}/soils\";TERRAMECH_PROJECT_VEHICLE_DIR=\"${PROJECT_SOURCE_DIR}/vehicles\";TERRAMECH_INSTALLED_SOIL_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/terramech/soils\";TERRAMECH_INSTALLED_VEHICLE_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/terramech/vehicles\"")

# GDAL (and the ~110 shared libraries it needs) in a module of its own, loaded with dlopen by
# gdal_loader.cpp on the first raster call, so that a program that reads no raster (terramech
# --help, a wheel or a report) never loads it. It is built from the same sources as the library
# (message.cpp and format.cpp give it one_line and the number format) and exports one function.
# In the build tree it sits where the install puts it relative to the programs
# (LIBDIR/terramech/ beside bin/, cli/, tests/, bench/), so both find it the same way.
add_library(terramech_gdal MODULE src/terrain/gdal_raster.cpp src/io/message.cpp
  src/io/format.cpp)
set_target_properties(terramech_gdal PROPERTIES PREFIX "" CXX_EXTENSIONS OFF
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/terramech)
target_compile_features(terramech_gdal PRIVATE cxx_std_20)
target_include_directories(terramech_gdal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(terramech_gdal PRIVATE GDAL::GDAL fmt::fmt-header-only terramech_warnings)
if(NOT TERRAMECH_SANITIZE AND NOT TERRAMECH_FUZZ)
  # Every symbol resolved at link time (the sanitizers' runtime is in the program, so not then).
  target_link_options(terramech_gdal PRIVATE LINKER:-z,defs)
endif()
set(TERRAMECH_GDAL_MODULE_NAME terramech_gdal${CMAKE_SHARED_MODULE_SUFFIX})
set_source_files_properties(src/terrain/gdal_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "TERRAMECH_GDAL_MODULE_NAME=\"${TERRAMECH_GDAL_MODULE_NAME}\";TERRAMECH_INSTALL_LIBDIR=\"${CMAKE_INSTALL_LIBDIR}\";TERRAMECH_INSTALL_FULL_LIBDIR=\"${CMAKE_INSTALL_FULL_LIBDIR}\"")
# Whatever links the library gets the module built too.
add_dependencies(terramech terramech_gdal)

if(TERRAMECH_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS terramech EXPORT terramechTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS terramech_gdal LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/terramech)
  install(DIRECTORY include/terramech DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/terramech/version.hpp
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/terramech)
  install(EXPORT terramechTargets NAMESPACE terramech::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terramech)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/terramechConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/terramechConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terramech)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/terramechConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/terramechConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/terramechConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terramech)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/soils ${PROJECT_SOURCE_DIR}/vehicles
    DESTINATION ${CMAKE_INSTALL_DATADIR}/terramech)
endif()
