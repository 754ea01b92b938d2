# The triangles an olsa_reconstruct report gives are the triangles of the mesh it wrote.
#   cmake -DTOOL=olsa_reconstruct -DCHECK_MESH=check_mesh -DINPUT=points -DOUTPUT=mesh.ply -DREPORT=r.json
#         -DVERTICES=60 -DARGS="a|b|..." -P check_triangle_count.cmake
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE "${OUTPUT}" "${REPORT}")
execute_process(COMMAND "${TOOL}" "${INPUT}" "${OUTPUT}" -vertices ${VERTICES} -report "${REPORT}" -quiet ${args}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "olsa_reconstruct failed (${rc})")
endif()
execute_process(COMMAND "${CHECK_MESH}" "${OUTPUT}" ${VERTICES} --stats RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES " triangles=([0-9]+)")
  message(FATAL_ERROR "check_mesh --stats failed: ${out}")
endif()
set(mesh_triangles ${CMAKE_MATCH_1})
file(READ "${REPORT}" json)
string(JSON report_triangles GET "${json}" triangles)
if(NOT report_triangles EQUAL mesh_triangles)
  message(FATAL_ERROR "the report gives ${report_triangles} triangles, the mesh has ${mesh_triangles}")
endif()
message(STATUS "${mesh_triangles} triangles in the mesh and the report")
