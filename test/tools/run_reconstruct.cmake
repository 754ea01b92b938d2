# Runs one olsa_reconstruct invocation through expect.sh and checks its -report file.
#   cmake -DEXPECT=expect.sh -DMODE=ok|fail -DOUTPUT=mesh -DREPORT=report.json|"" -DARGS="tool|arg|..."
#         [-DVERTICES=N] [-DFLOAT64=ON|OFF] [-DMESSAGE=text] [-DCUTS=ON -DCHECK_MESH=check_mesh
#         [-DCLOSED=ON] [-DMIN_CUTS=N] [-DMAX_CUTS=N] [-DCOMPONENTS=N] [-DEULER=N] [-DSPLIT=name] [-DTRIALS=N] [-DDOMAIN=hull|data] [-DVOLUME_MIN=v]
#         [-DVOLUME_MAX=v]]
#         -P run_reconstruct.cmake
# ok:   expect.sh ok, then the report exists and holds every required key (numbers where numbers
#       are due, level_errors an array of at least 2), vertices == VERTICES if given.
# fail: expect.sh fail (non-zero exit, message, no mesh), and no report (nor its temporary).
# help: expect.sh help, and every option line of -h states a default.
# MESSAGE: the tool's output must contain this text (any mode).
# CUTS (a -cuts run, ok mode): the report of the cut pipeline instead (points, vertices,
#       triangles, boundary_edges, non_manifold_edges, components, cuts and shells arrays, the
#       shells' points and vertices adding up to the totals, at least MIN_CUTS / at most MAX_CUTS
#       cuts, COMPONENTS components), and check_mesh --stats (--closed with CLOSED) on the mesh,
#       whose counts must equal the report's (and its Euler characteristic be EULER, its signed
#       volume lie in [VOLUME_MIN, VOLUME_MAX]).
string(REPLACE "|" ";" command "${ARGS}")
set(message_args "")
if(DEFINED MESSAGE)
  set(message_args --message "${MESSAGE}")
endif()
if(REPORT)
  file(REMOVE "${REPORT}")
  file(GLOB stale "${REPORT}.tmp-*")
  if(stale)
    file(REMOVE ${stale})
  endif()
endif()
execute_process(COMMAND bash "${EXPECT}" ${MODE} "${OUTPUT}" ${message_args} -- ${command}
  RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
message("${log}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "expect.sh ${MODE} failed")
endif()

if(MODE STREQUAL "help")
  include("${CMAKE_CURRENT_LIST_DIR}/check_help.cmake")
  olsa_check_help("${command}" 17)
  return()
endif()

if(NOT REPORT)
  return()
endif()
file(GLOB leftovers "${REPORT}.tmp-*")
if(leftovers)
  message(FATAL_ERROR "temporary report left behind: ${leftovers}")
endif()
if(MODE STREQUAL "fail")
  if(EXISTS "${REPORT}")
    message(FATAL_ERROR "report ${REPORT} must not exist after a failure")
  endif()
  return()
endif()

if(NOT EXISTS "${REPORT}")
  message(FATAL_ERROR "no report ${REPORT}")
endif()
file(READ "${REPORT}" json)
if(CUTS)
  include("${CMAKE_CURRENT_LIST_DIR}/check_cut_report.cmake")
  olsa_check_cut_report()
  return()
endif()
set(numbers points vertices triangles initial_error final_error initial_rms final_rms final_max iterations
    accepted seconds iterations_per_second seed init_seconds anneal_seconds initial_temperature skipped_points)
set(strings init heights input output)
foreach(key IN LISTS numbers strings)
  string(JSON type ERROR_VARIABLE error TYPE "${json}" ${key})
  if(error)
    message(FATAL_ERROR "report: missing key '${key}': ${error}")
  endif()
  list(FIND strings ${key} is_string)
  if(is_string GREATER -1)
    set(want STRING)
  else()
    set(want NUMBER)
  endif()
  if(NOT type STREQUAL want)
    message(FATAL_ERROR "report: '${key}' is ${type}, expected ${want}")
  endif()
endforeach()
string(JSON levels ERROR_VARIABLE error LENGTH "${json}" level_errors)
if(error OR levels LESS 2)
  message(FATAL_ERROR "report: level_errors must be an array of at least 2 values (${error})")
endif()
string(JSON planes ERROR_VARIABLE error LENGTH "${json}" plane)
if(error OR NOT planes EQUAL 4)
  message(FATAL_ERROR "report: plane must be [a, b, c, d] (${error})")
endif()
string(JSON initial GET "${json}" initial_error)
string(JSON final GET "${json}" final_error)
# if() compares numbers as doubles.
if(final GREATER initial)
  message(FATAL_ERROR "report: final_error ${final} > initial_error ${initial}")
endif()
if(DEFINED VERTICES)
  string(JSON vertices GET "${json}" vertices)
  if(NOT vertices EQUAL VERTICES)
    message(FATAL_ERROR "report: ${vertices} vertices, expected ${VERTICES}")
  endif()
endif()
if(DEFINED FLOAT64)
  string(JSON float64 GET "${json}" float64)  # a JSON boolean reads as ON / OFF
  if(NOT float64 STREQUAL FLOAT64)
    message(FATAL_ERROR "report: float64 is ${float64}, expected ${FLOAT64}")
  endif()
endif()
message(STATUS "report ${REPORT}: every required key present")
