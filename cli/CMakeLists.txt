add_executable(terramech_cli
  main.cpp
  completion.cpp
  buffered_stdout.cpp
  common.cpp
  progress_line.cpp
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
  route_command.cpp
  campaign_command.cpp
  dimension_command.cpp
  terrain_generate.cpp
  terrain_render.cpp
)
set_target_properties(terramech_cli PROPERTIES OUTPUT_NAME terramech CXX_EXTENSIONS OFF)
if(TERRAMECH_UNITY_BUILD)
  set_target_properties(terramech_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
endif()
target_link_libraries(terramech_cli PRIVATE terramech::terramech CLI11::CLI11 fmt::fmt-header-only
  terramech_warnings)
target_compile_definitions(terramech_cli PRIVATE
  TERRAMECH_PROJECT_SOIL_DIR="${PROJECT_SOURCE_DIR}/soils"
  TERRAMECH_PROJECT_VEHICLE_DIR="${PROJECT_SOURCE_DIR}/vehicles"
  TERRAMECH_INSTALLED_SOIL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/terramech/soils"
  TERRAMECH_INSTALLED_VEHICLE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/terramech/vehicles")
# The interpreter `campaign --workers` and `--scheduler` run Dask with: the build's, where the
# Python package and its dependencies are (TERRAMECH_PYTHON overrides it at run time).
if(Python3_EXECUTABLE)
  set(terramech_cli_python "${Python3_EXECUTABLE}")
else()
  set(terramech_cli_python "python3")
endif()
set_property(SOURCE campaign_command.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TERRAMECH_PYTHON_EXECUTABLE="${terramech_cli_python}")
if(TERRAMECH_INSTALL)
  install(TARGETS terramech_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The man page, generated from the help by help2man (Debian package help2man), and the bash
# completion script, generated from the CLI11 app by the tool itself: both in the build tree
# (terramech.1, terramech.bash) and installed. Without help2man (`bash scripts/install-deps.sh
# --core` does not install it) the man page is skipped, with a message.
find_program(TERRAMECH_HELP2MAN help2man)
set(TERRAMECH_BASH_COMPLETION ${PROJECT_BINARY_DIR}/terramech.bash CACHE INTERNAL "")
set(terramech_doc_files ${TERRAMECH_BASH_COMPLETION})
if(TERRAMECH_HELP2MAN)
  set(TERRAMECH_MAN_PAGE ${PROJECT_BINARY_DIR}/terramech.1 CACHE INTERNAL "")
  add_custom_command(OUTPUT ${TERRAMECH_MAN_PAGE}
    COMMAND ${TERRAMECH_HELP2MAN} --no-info --help-option=--help-all --version-option=--version
      "--name=vehicle-terrain mechanics for rover and off-road vehicle design"
      --section=1 --output=${TERRAMECH_MAN_PAGE} $<TARGET_FILE:terramech_cli>
    DEPENDS terramech_cli
    COMMENT "Generating the man page terramech.1 with help2man"
    VERBATIM)
  list(APPEND terramech_doc_files ${TERRAMECH_MAN_PAGE})
else()
  set(TERRAMECH_MAN_PAGE "" CACHE INTERNAL "")
  message(STATUS "terramech: the man page is skipped: no help2man (help2man); "
    "bash scripts/install-deps.sh installs it")
endif()
add_custom_command(OUTPUT ${TERRAMECH_BASH_COMPLETION}
  COMMAND $<TARGET_FILE:terramech_cli> --bash-completion > ${TERRAMECH_BASH_COMPLETION}
  DEPENDS terramech_cli
  COMMENT "Generating the bash completion terramech.bash")
add_custom_target(terramech_docs ALL DEPENDS ${terramech_doc_files})
if(TERRAMECH_INSTALL)
  if(TERRAMECH_MAN_PAGE)
    install(FILES ${TERRAMECH_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endif()
  install(FILES ${TERRAMECH_BASH_COMPLETION} DESTINATION
    ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME terramech)
endif()
