# Every mesh format olsa_reconstruct writes reads back in olsa_evaluate as the same mesh: for each
# of .ply, .obj, .vtk, .stl and .off, the same run (same seed) writes the mesh, and olsa_evaluate's
# distance figures of the file equal, to the last digit, those olsa_reconstruct reports for the mesh
# as written (float32 or float64 coordinates as the report's float64 key says, FLOAT64 expected).
# cmake -DRECONSTRUCT=... -DEVALUATE=... -DSCAN=... -DOUT=stem -DARGS="arg|arg|..." -DFLOAT64=ON|OFF
#       -P check_formats_round_trip.cmake
string(REPLACE "|" ";" args "${ARGS}")
set(figures vertices triangles rms_cloud_to_mesh max_cloud_to_mesh rms_mesh_to_cloud max_mesh_to_cloud hausdorff
    two_sided_rms)
foreach(ext ply obj vtk stl off)
  set(mesh "${OUT}.${ext}")
  execute_process(COMMAND "${RECONSTRUCT}" "${SCAN}" "${mesh}" ${args} -report "${OUT}_${ext}_reconstruct.json"
                  RESULT_VARIABLE status OUTPUT_VARIABLE log ERROR_VARIABLE log)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "olsa_reconstruct -> ${mesh} failed (${status}):\n${log}")
  endif()
  string(REGEX MATCH "Saving [^\n]*" saving "${log}")
  message(STATUS "${saving}")
  execute_process(COMMAND "${EVALUATE}" "${SCAN}" "${mesh}" -report "${OUT}_${ext}_evaluate.json" -quiet
                  RESULT_VARIABLE status OUTPUT_VARIABLE log ERROR_VARIABLE log)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "olsa_evaluate ${mesh} failed (${status}):\n${log}")
  endif()
  file(READ "${OUT}_${ext}_reconstruct.json" reconstruct)
  file(READ "${OUT}_${ext}_evaluate.json" evaluate)
  string(JSON float64 GET "${reconstruct}" float64)
  if((float64 AND NOT FLOAT64) OR (FLOAT64 AND NOT float64))
    message(FATAL_ERROR "${mesh}: float64 is ${float64}, expected ${FLOAT64}")
  endif()
  foreach(key IN LISTS figures)
    string(JSON a GET "${reconstruct}" ${key})
    string(JSON b GET "${evaluate}" ${key})
    if(NOT a STREQUAL b)
      message(FATAL_ERROR "${mesh}: ${key} is ${a} in olsa_reconstruct's report, ${b} read back by olsa_evaluate")
    endif()
  endforeach()
  string(JSON rms GET "${evaluate}" rms_cloud_to_mesh)
  message(STATUS "${mesh}: read back, cloud->mesh RMS ${rms}")
endforeach()
