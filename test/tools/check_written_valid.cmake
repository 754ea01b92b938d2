# A written mesh is valid as written: olsa_reconstruct's file, read back by olsa_evaluate, has no
# folded and no degenerate triangle (float32 is written only when its rounding breaks none).
# EVALUATE_ARGS gives olsa_evaluate the plane olsa_reconstruct used (its folds are counted in it).
# cmake -DRECONSTRUCT=... -DEVALUATE=... -DSCAN=... -DOUT=mesh.ply "-DARGS=a|b|..." ["-DEVALUATE_ARGS=a|b|..."]
#       [-DFLOAT64=ON|OFF] -P check_written_valid.cmake
string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "|" ";" evaluate_args "${EVALUATE_ARGS}")
execute_process(COMMAND "${RECONSTRUCT}" "${SCAN}" "${OUT}" ${args} -report "${OUT}.json" -quiet RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "olsa_reconstruct failed (${status})")
endif()
execute_process(COMMAND "${EVALUATE}" "${SCAN}" "${OUT}" ${evaluate_args} -report "${OUT}.eval.json" -quiet
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "olsa_evaluate failed (${status})")
endif()
file(READ "${OUT}.json" report)
string(JSON float64 GET "${report}" float64)
file(READ "${OUT}.eval.json" json)
foreach(key folded_triangles degenerate_triangles)
  string(JSON value GET "${json}" ${key})
  if(NOT value EQUAL 0)
    message(FATAL_ERROR "${OUT} (float64 ${float64}): ${key} = ${value}")
  endif()
endforeach()
if(DEFINED FLOAT64 AND NOT float64 STREQUAL FLOAT64)
  message(FATAL_ERROR "report: float64 is ${float64}, expected ${FLOAT64}")
endif()
message(STATUS "${OUT}: no folded or degenerate triangle, float64 ${float64}")
