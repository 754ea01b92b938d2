# Runs one olsa_evaluate case, optionally after olsa_reconstruct has written the mesh to evaluate.
#   cmake -DEXPECT=expect.sh -DMODE=ok|fail|help -DREPORT=report.json -DARGS="olsa_evaluate|arg|..."
#         [-DRECONSTRUCT="olsa_reconstruct|arg|..."] [-DCLEAN=ON] [-DVALUES="key=number;..."]
#         -P run_evaluate.cmake
# RECONSTRUCT: run first; it must succeed (exit 0).
# ok:   expect.sh ok with the report as its output, then every required key is a number,
#       covered + uncovered = points, hausdorff = max(max_3d, mesh_to_cloud_max), rms <= max, the
#       issue-13 names equal the earlier keys, percent_of_diagonal holds numbers, two_sided_rms lies
#       between both directions' RMS;
#       CLEAN: a valid height-field disc (no degenerate, non-manifold, inconsistent or folded
#       triangles, one boundary loop, every point covered); VALUES: exact expected numbers.
# fail: expect.sh fail (non-zero exit below 128, a message, no report nor temporary).
# help: exit 0 and every option line of -h states a default.
string(REPLACE "|" ";" command "${ARGS}")

if(MODE STREQUAL "help")
  include("${CMAKE_CURRENT_LIST_DIR}/check_help.cmake")
  olsa_check_help("${command}" 6)
  return()
endif()

if(RECONSTRUCT)
  string(REPLACE "|" ";" reconstruct "${RECONSTRUCT}")
  execute_process(COMMAND ${reconstruct} RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
  message("${log}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "olsa_reconstruct failed (${rc})")
  endif()
endif()

execute_process(COMMAND bash "${EXPECT}" ${MODE} "${REPORT}" -- ${command}
  RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
message("${log}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "expect.sh ${MODE} failed")
endif()
if(MODE STREQUAL "fail")
  return()
endif()

file(READ "${REPORT}" json)
set(numbers rms_3d mean_3d max_3d p95_3d hausdorff mesh_to_cloud_rms mesh_to_cloud_max rms_vertical max_vertical
    sse_vertical points vertices triangles covered_points uncovered_points degenerate_triangles non_manifold_edges
    inconsistent_edges boundary_edges boundary_loops folded_triangles samples rms_cloud_to_mesh max_cloud_to_mesh
    rms_mesh_to_cloud max_mesh_to_cloud two_sided_rms median_spacing diagonal cloud_diagonal)
foreach(key IN LISTS numbers)
  string(JSON type ERROR_VARIABLE error TYPE "${json}" ${key})
  if(error)
    message(FATAL_ERROR "report: missing key '${key}': ${error}")
  endif()
  if(NOT type STREQUAL "NUMBER")
    message(FATAL_ERROR "report: '${key}' is ${type}, expected NUMBER")
  endif()
  string(JSON ${key} GET "${json}" ${key})
endforeach()
foreach(key rms_mesh_to_cloud max_mesh_to_cloud two_sided_rms hausdorff median_spacing)
  string(JSON type ERROR_VARIABLE error TYPE "${json}" percent_of_diagonal ${key})
  if(error OR NOT type STREQUAL "NUMBER")
    message(FATAL_ERROR "report: percent_of_diagonal.${key} missing or not a number (${type}${error})")
  endif()
endforeach()
foreach(pair "rms_3d|rms_cloud_to_mesh" "max_3d|max_cloud_to_mesh" "mesh_to_cloud_rms|rms_mesh_to_cloud"
             "mesh_to_cloud_max|max_mesh_to_cloud" "cloud_diagonal|diagonal")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 old_key)
  list(GET pair 1 new_key)
  string(JSON old_value GET "${json}" ${old_key})
  string(JSON new_value GET "${json}" ${new_key})
  if(NOT old_value STREQUAL new_value)
    message(FATAL_ERROR "report: ${old_key} ${old_value} != ${new_key} ${new_value}")
  endif()
endforeach()
# two_sided_rms lies between the two RMS values.
if((two_sided_rms LESS rms_3d AND two_sided_rms LESS mesh_to_cloud_rms) OR
   (two_sided_rms GREATER rms_3d AND two_sided_rms GREATER mesh_to_cloud_rms))
  message(FATAL_ERROR "report: two_sided_rms ${two_sided_rms} outside [${rms_3d}, ${mesh_to_cloud_rms}]")
endif()
math(EXPR sum "${covered_points} + ${uncovered_points}")
if(NOT sum EQUAL points)
  message(FATAL_ERROR "report: covered ${covered_points} + uncovered ${uncovered_points} != points ${points}")
endif()
if(max_3d GREATER mesh_to_cloud_max)
  set(larger ${max_3d})
else()
  set(larger ${mesh_to_cloud_max})
endif()
if(NOT hausdorff EQUAL larger)
  message(FATAL_ERROR "report: hausdorff ${hausdorff} != max(max_3d ${max_3d}, mesh_to_cloud_max ${mesh_to_cloud_max})")
endif()
if(rms_3d GREATER max_3d OR p95_3d GREATER max_3d OR mean_3d GREATER rms_3d OR rms_vertical GREATER max_vertical)
  message(FATAL_ERROR "report: inconsistent statistics (mean <= rms <= max, p95 <= max)")
endif()
if(CLEAN)
  foreach(key degenerate_triangles non_manifold_edges inconsistent_edges folded_triangles uncovered_points)
    if(NOT ${key} EQUAL 0)
      message(FATAL_ERROR "report: ${key} = ${${key}}, expected 0 for an olsa_reconstruct mesh")
    endif()
  endforeach()
  if(NOT boundary_loops EQUAL 1)
    message(FATAL_ERROR "report: ${boundary_loops} boundary loops, expected 1")
  endif()
  # The true distance never exceeds the vertical one.
  if(rms_3d GREATER rms_vertical OR max_3d GREATER max_vertical)
    message(FATAL_ERROR "report: 3D distances exceed the vertical residuals")
  endif()
endif()
foreach(pair IN LISTS VALUES)
  string(REPLACE "=" ";" kv "${pair}")
  list(GET kv 0 key)
  list(GET kv 1 want)
  string(JSON got GET "${json}" ${key})
  if(NOT got EQUAL want)
    message(FATAL_ERROR "report: ${key} = ${got}, expected ${want}")
  endif()
endforeach()
message(STATUS "report ${REPORT}: every required key present and consistent")
