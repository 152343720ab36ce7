# Installs the build tree into a scratch prefix, then configures, builds and runs the consumer.
set(prefix "${BUILD_DIR}/package-test/prefix")
file(REMOVE_RECURSE "${BUILD_DIR}/package-test")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${BUILD_DIR}/package-test/build"
  -G Ninja -DCMAKE_PREFIX_PATH=${prefix} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${BUILD_DIR}/package-test/build" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer failed")
endif()
execute_process(COMMAND "${BUILD_DIR}/package-test/build/consumer" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the consumer failed")
endif()
# The installed tool finds its GDAL module (LIBDIR/terramech/terramech_gdal.so) from its own
# directory, in this scratch prefix as in any other: it writes a GeoTIFF and reads it back.
file(GLOB_RECURSE modules "${prefix}/*/terramech_gdal.so")
if(NOT modules)
  message(FATAL_ERROR "the GDAL module terramech_gdal.so was not installed under ${prefix}")
endif()
if(EXISTS "${prefix}/bin/terramech")
  set(tif "${BUILD_DIR}/package-test/site.tif")
  execute_process(COMMAND "${prefix}/bin/terramech" terrain generate --size 4m --resolution 0.5m
    -o "${tif}" RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(rc)
    message(FATAL_ERROR "the installed terramech cannot write a GeoTIFF: ${err}")
  endif()
  execute_process(COMMAND "${prefix}/bin/terramech" terrain stats "${tif}"
    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(rc)
    message(FATAL_ERROR "the installed terramech cannot read a GeoTIFF: ${err}")
  endif()
endif()
# The installed Python package imports from the scratch prefix's site-packages (when built) and
# reads the GeoTIFF above through the GDAL module installed beside its _terramech.
load_cache("${BUILD_DIR}" READ_WITH_PREFIX tm_ TERRAMECH_PYTHON_INSTALL_DIR Python3_EXECUTABLE)
if(tm_TERRAMECH_PYTHON_INSTALL_DIR AND EXISTS "${BUILD_DIR}/python/terramech/__init__.py")
  set(site "${prefix}/${tm_TERRAMECH_PYTHON_INSTALL_DIR}")
  if(IS_ABSOLUTE "${tm_TERRAMECH_PYTHON_INSTALL_DIR}")
    set(site "${tm_TERRAMECH_PYTHON_INSTALL_DIR}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${site}" ${tm_Python3_EXECUTABLE}
    -c "import terramech; assert terramech.__file__.startswith('${site}'); print(terramech.load_soil('lunar-regolith').n); assert terramech.terrain_stats('${BUILD_DIR}/package-test/site.tif')['columns'] == 8"
    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(rc)
    message(FATAL_ERROR "the installed Python package does not import from ${site}: ${err}")
  endif()
endif()
message(STATUS "find_package(terramech) works")
