# The cloud's colours and intensities reach the mesh's vertices, normals on request: a coloured
# grid (red grows with x) is written as PLY, reconstructed three ways and the headers checked;
# with -no_attributes the mesh is positions only.
# cmake -DRECONSTRUCT=... -DOUT=dir -P check_attributes.cmake
file(MAKE_DIRECTORY "${OUT}")
set(body "")
set(count 0)
foreach(y RANGE 0 19)
  foreach(x RANGE 0 19)
    math(EXPR red "${x} * 12")
    math(EXPR z "(${x} * ${y}) % 7")
    string(APPEND body "${x} ${y} 0.${z} ${red} 90 30 ${y}.5\n")
    math(EXPR count "${count} + 1")
  endforeach()
endforeach()
file(WRITE "${OUT}/grid.ply" "ply\nformat ascii 1.0\nelement vertex ${count}\nproperty float x\nproperty float y\n"
     "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nproperty float intensity\n"
     "end_header\n${body}")

function(reconstruct name)
  execute_process(COMMAND "${RECONSTRUCT}" "${OUT}/grid.ply" "${OUT}/${name}" -vertices 40 -iterations 4000 -ascii
                          -no_evaluate -quiet ${ARGN} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "olsa_reconstruct ${name} ${ARGN} failed (${status})")
  endif()
  file(READ "${OUT}/${name}" text)
  set(text "${text}" PARENT_SCOPE)
endfunction()

reconstruct(colored.ply)
foreach(property "property uchar red" "property float intensity")
  string(FIND "${text}" "${property}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "colored.ply lacks '${property}'")
  endif()
endforeach()
string(FIND "${text}" "property float nx" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "colored.ply has normals without -normals")
endif()
# Every vertex is green 90, blue 30 (means of equal values) with red a multiple-of-12 mean.
string(REGEX MATCHALL "\n[-0-9.e]+ [-0-9.e]+ [-0-9.e]+ [0-9]+ 90 30 [-0-9.e]+" rows "${text}")
list(LENGTH rows n)
if(NOT n EQUAL 40)
  message(FATAL_ERROR "colored.ply: ${n} of 40 vertex rows have green 90 and blue 30")
endif()

reconstruct(normals.ply -normals)
string(FIND "${text}" "property float nx" at)
if(at EQUAL -1)
  message(FATAL_ERROR "normals.ply lacks normals with -normals")
endif()

reconstruct(plain.ply -no_attributes)
foreach(property "red" "intensity" "nx")
  string(FIND "${text}" "property uchar ${property}" at1)
  string(FIND "${text}" "property float ${property}" at2)
  if(NOT at1 EQUAL -1 OR NOT at2 EQUAL -1)
    message(FATAL_ERROR "plain.ply has '${property}' with -no_attributes")
  endif()
endforeach()

reconstruct(mesh.obj)
string(REGEX MATCH "\nf [0-9]+//[0-9]+ " face "${text}")
if(NOT face)
  message(FATAL_ERROR "mesh.obj faces do not refer to vertex normals")
endif()
message(STATUS "attributes: colours and intensities written, normals on request and in OBJ, none with -no_attributes")
