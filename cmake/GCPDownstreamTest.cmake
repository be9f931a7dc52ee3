# Installs the build tree into a fresh prefix, then configures, builds and
# runs the project test/downstream against that prefix only.
#
#   cmake -DGCP_BUILD_DIR=<build tree> -DGCP_SOURCE_DIR=<repo root>
#         -DGCP_WORK_DIR=<scratch dir> [-DGCP_CONFIG=<config>]
#         [-DGCP_CXX_COMPILER=<c++>] [-DGCP_GENERATOR=<generator>]
#         -P GCPDownstreamTest.cmake

foreach(_var IN ITEMS GCP_BUILD_DIR GCP_SOURCE_DIR GCP_WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "GCPDownstreamTest.cmake: ${_var} is not set")
  endif()
endforeach()
if(NOT GCP_CONFIG)
  set(GCP_CONFIG Release)
endif()

set(_prefix "${GCP_WORK_DIR}/prefix")
set(_build "${GCP_WORK_DIR}/build")
file(REMOVE_RECURSE "${GCP_WORK_DIR}")
file(MAKE_DIRECTORY "${GCP_WORK_DIR}")

function(gcp_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc
                  OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  message("${_out}")
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "downstream test: ${what} failed (${_rc})")
  endif()
  set(GCP_STEP_OUTPUT "${_out}" PARENT_SCOPE)
endfunction()

gcp_step("install" "${CMAKE_COMMAND}" --install "${GCP_BUILD_DIR}"
         --prefix "${_prefix}" --config "${GCP_CONFIG}")

file(GLOB_RECURSE _config_file "${_prefix}/*/Global_conformal_parameterizationConfig.cmake")
list(LENGTH _config_file _n)
if(NOT _n EQUAL 1)
  message(FATAL_ERROR "downstream test: expected one installed Global_conformal_parameterizationConfig.cmake, found '${_config_file}'")
endif()
if(NOT EXISTS "${_prefix}/include/CGAL/Global_conformal_parameterization/Error_code.h")
  message(FATAL_ERROR "downstream test: the headers were not installed")
endif()
get_filename_component(_config_dir "${_config_file}" DIRECTORY)

set(_configure "${CMAKE_COMMAND}" -S "${GCP_SOURCE_DIR}/test/downstream" -B "${_build}"
    "-DCMAKE_BUILD_TYPE=${GCP_CONFIG}"
    "-DCMAKE_PREFIX_PATH=${_prefix}"
    "-DGlobal_conformal_parameterization_DIR=${_config_dir}"
    -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
if(GCP_CXX_COMPILER)
  list(APPEND _configure "-DCMAKE_CXX_COMPILER=${GCP_CXX_COMPILER}")
endif()
if(GCP_GENERATOR)
  list(APPEND _configure -G "${GCP_GENERATOR}")
endif()
gcp_step("configure" ${_configure})
gcp_step("build" "${CMAKE_COMMAND}" --build "${_build}" --config "${GCP_CONFIG}")

# The app must have been compiled against the installed headers, not the
# source tree's (the Makefile and Ninja generators write compile commands).
if(EXISTS "${_build}/compile_commands.json")
  file(READ "${_build}/compile_commands.json" _commands)
  string(FIND "${_commands}" "${_prefix}/include" _uses_prefix)
  string(FIND "${_commands}" "${GCP_SOURCE_DIR}/include" _uses_source)
  if(_uses_prefix EQUAL -1 OR NOT _uses_source EQUAL -1)
    message(FATAL_ERROR "downstream test: the app was not compiled against ${_prefix}/include")
  endif()
endif()

find_program(_app NAMES app PATHS "${_build}" "${_build}/${GCP_CONFIG}" NO_DEFAULT_PATH)
if(NOT _app)
  message(FATAL_ERROR "downstream test: the app was not built")
endif()
gcp_step("run" "${_app}")
if(NOT GCP_STEP_OUTPUT MATCHES "Global_conformal_parameterization [0-9]+\\.[0-9]+\\.[0-9]+ found: OK means \"Success\"")
  message(FATAL_ERROR "downstream test: unexpected output of the app")
endif()
find_program(_client NAMES client PATHS "${_build}" "${_build}/${GCP_CONFIG}" NO_DEFAULT_PATH)
if(NOT _client)
  message(FATAL_ERROR "downstream test: the client was not built")
endif()
gcp_step("client" "${_client}" "${GCP_SOURCE_DIR}/data/eight.off" "${_build}")
if(NOT GCP_STEP_OUTPUT MATCHES "client: all checks passed")
  message(FATAL_ERROR "downstream test: the client failed")
endif()
message("downstream test: passed")
