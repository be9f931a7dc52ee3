# Runs gcparam once and checks what it did (ctest cases of examples/CMakeLists.txt).
#
#   cmake -DGCPARAM=exe -DARGS="a|b|c" [-DEXPECT_RC=n|any] [-DINPUT=file] [-DREPORT=file.json]
#         [-DCHECKS="key.path=value|key.path~text|..."] [-DOUTPUT=file] [-DRENAME_INPUT_INVALID_UTF8=ON]
#         [-DQUIET=ON] [-DLAUNCHER="mpiexec|-n|2"] -P GCPRunGcparam.cmake
#
# ARGS and CHECKS are separated by '|'. EXPECT_RC "any" accepts 0 and 1 (a
# result or a clean refusal, for maps that other work is still improving);
# another status, a crash, fails. EXPECT_RC "documented" accepts 0-3 (the
# fuzz corpus), and a success only without a null (NaN) in the report. A
# sanitizer report on standard error fails every run. INPUT must be unchanged by the run (its
# SHA-256 is compared). In CHECKS, a key path goes through the JSON report
# with '.' (array elements by index); "=" compares the value, "~" looks for
# a substring. OUTPUT must begin with gcparam's comment on its mesh.
# RENAME_INPUT_INVALID_UTF8 runs gcparam on a copy of INPUT whose name holds
# the byte 0xFF, which is not UTF-8. QUIET requires an empty standard error
# (a successful run prints nothing error-like). LAUNCHER ('|'-separated)
# runs gcparam through another program, such as mpiexec.

string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "|" ";" launcher "${LAUNCHER}")
if(RENAME_INPUT_INVALID_UTF8)
  string(ASCII 255 byte)
  get_filename_component(extension "${INPUT}" EXT)
  get_filename_component(directory "${REPORT}" DIRECTORY)
  set(renamed "${directory}/name${byte}${extension}")
  file(COPY_FILE "${INPUT}" "${renamed}")
  list(TRANSFORM args REPLACE "^INPUT$" "${renamed}")
endif()
if(INPUT)
  file(SHA256 "${INPUT}" input_before)
endif()
if(REPORT)
  file(REMOVE "${REPORT}")
endif()
if(OUTPUT)
  file(REMOVE "${OUTPUT}")
endif()

execute_process(COMMAND ${launcher} "${GCPARAM}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")

# A sanitizer's report, or a status no one documented, fails whatever was expected.
if(err MATCHES "Sanitizer|runtime error:")
  message(FATAL_ERROR "gcparam's run has a sanitizer report")
endif()
if(EXPECT_RC STREQUAL "documented")
  if(NOT rc MATCHES "^[0-3]$")
    message(FATAL_ERROR "gcparam exited with '${rc}', none of the documented statuses 0-3")
  endif()
  # A success reports only finite numbers (the JSON writer turns NaN and
  # infinities into null).
  if(rc STREQUAL "0" AND EXISTS "${REPORT}")
    file(READ "${REPORT}" json)
    if(json MATCHES ": null")
      message(FATAL_ERROR "gcparam succeeded with a non-finite number in its report")
    endif()
  endif()
elseif(EXPECT_RC STREQUAL "any")
  if(NOT (rc STREQUAL "0" OR rc STREQUAL "1"))
    message(FATAL_ERROR "gcparam exited with '${rc}', expected 0 or 1")
  endif()
elseif(NOT rc STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "gcparam exited with '${rc}', expected ${EXPECT_RC}")
endif()

if(QUIET AND NOT err STREQUAL "")
  message(FATAL_ERROR "gcparam wrote to standard error: '${err}'")
endif()

if(INPUT)
  file(SHA256 "${INPUT}" input_after)
  if(NOT input_before STREQUAL input_after)
    message(FATAL_ERROR "gcparam modified its input ${INPUT}")
  endif()
endif()

if(CHECKS)
  file(READ "${REPORT}" json)
  string(REPLACE "|" ";" checks "${CHECKS}")
  foreach(check IN LISTS checks)
    if(check MATCHES "^([^=~]+)([=~])(.*)$")
      set(key "${CMAKE_MATCH_1}")
      set(operation "${CMAKE_MATCH_2}")
      set(expected "${CMAKE_MATCH_3}")
    else()
      message(FATAL_ERROR "bad check '${check}'")
    endif()
    string(REPLACE "." ";" path "${key}")
    string(JSON value ERROR_VARIABLE error GET "${json}" ${path})
    if(error)
      message(FATAL_ERROR "the report has no ${key}: ${error}")
    endif()
    if(operation STREQUAL "=" AND NOT value STREQUAL expected)
      message(FATAL_ERROR "report ${key} is '${value}', expected '${expected}'")
    endif()
    if(operation STREQUAL "~")
      string(FIND "${value}" "${expected}" found)
      if(found EQUAL -1)
        message(FATAL_ERROR "report ${key} is '${value}', which does not contain '${expected}'")
      endif()
    endif()
  endforeach()
endif()

if(OUTPUT)
  file(STRINGS "${OUTPUT}" head LIMIT_COUNT 2)
  if(NOT head MATCHES "# gcparam: the mesh that was mapped, made from ")
    message(FATAL_ERROR "${OUTPUT} does not begin with gcparam's comment on its mesh: '${head}'")
  endif()
endif()
