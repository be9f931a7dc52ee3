# Runs gcparam twice on one input and requires the same report, but for its
# timings, and the same UV file, byte for byte (issue 23: determinism).
#
#   cmake -DGCPARAM=exe -DINPUT=mesh -DWORK_DIR=dir -P GCPSameReport.cmake

foreach(run first second)
  execute_process(COMMAND "${GCPARAM}" "${INPUT}" --report "${WORK_DIR}/same_${run}.json"
                          --uv "${WORK_DIR}/same_${run}.obj"
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "gcparam exited with '${rc}' on the ${run} run")
  endif()
  file(READ "${WORK_DIR}/same_${run}.json" json)
  string(JSON json REMOVE "${json}" timings_ms) # wall clock: differs from run to run
  set(report_${run} "${json}")
endforeach()
if(NOT report_first STREQUAL report_second)
  message(FATAL_ERROR "the two runs' reports differ beyond their timings")
endif()
file(SHA256 "${WORK_DIR}/same_first.obj" uv_first)
file(SHA256 "${WORK_DIR}/same_second.obj" uv_second)
if(NOT uv_first STREQUAL uv_second)
  message(FATAL_ERROR "the two runs' UV files differ")
endif()
