add_executable(terramech_cli
  main.cpp
  buffered_stdout.cpp
  common.cpp
  output_file.cpp
  output_options.cpp
  calculator_output.cpp
  wheel_command.cpp
  track_command.cpp
  report_command.cpp
  mfp_command.cpp
  curve_command.cpp
  compare_command.cpp
  fit_command.cpp
  synth_command.cpp
  sweep_output.cpp
  soil_command.cpp
  vehicle_command.cpp
  terrain_command.cpp
  drive_command.cpp
  drive_html.cpp
  dimension_command.cpp
  terrain_generate.cpp
  terrain_stats.cpp
  terrain_traversability.cpp
  terrain_render.cpp
)
set_target_properties(terramech_cli PROPERTIES OUTPUT_NAME terramech CXX_EXTENSIONS OFF)
target_link_libraries(terramech_cli PRIVATE terramech::terramech CLI11::CLI11 terramech_warnings)
target_compile_definitions(terramech_cli PRIVATE
  TERRAMECH_PROJECT_SOIL_DIR="${PROJECT_SOURCE_DIR}/soils"
  TERRAMECH_PROJECT_VEHICLE_DIR="${PROJECT_SOURCE_DIR}/vehicles"
  TERRAMECH_INSTALLED_SOIL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/terramech/soils"
  TERRAMECH_INSTALLED_VEHICLE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/terramech/vehicles")
if(TERRAMECH_INSTALL)
  install(TARGETS terramech_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
