# install.consumer installs the current build into a scratch prefix, then builds and runs a small
# consumer project against it (find_package(olsa CONFIG REQUIRED), and pkg-config's olsa.pc).
# install.shared_consumer does the same for a BUILD_SHARED_LIBS=ON build of the same sources
# (modules and tools only), and checks the libraries' SONAME and the installed tools' RPATH.
set(olsa_tools "")
foreach(tool olsa_reconstruct olsa_evaluate olsa_triangulate olsa_tiles)
  if(TARGET ${tool})
    list(APPEND olsa_tools ${tool})
  endif()
endforeach()
string(JOIN "|" olsa_tools_arg ${olsa_tools})
set(common_args
  "-DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
  "-DGENERATOR=${CMAKE_GENERATOR}"
  "-DC_COMPILER=${CMAKE_C_COMPILER}"
  "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DVERSION=${PROJECT_VERSION}"
  "-DSOVERSION=${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
add_test(NAME install.consumer
  COMMAND "${CMAKE_COMMAND}"
    "-DOLSA_BINARY_DIR=${olsa_BINARY_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}"
    "-DCONFIG=$<CONFIG>"
    "-DSANITIZE=${OLSA_SANITIZE}"
    "-DSHARED=${BUILD_SHARED_LIBS}"
    "-DTOOLS=${olsa_tools_arg}"
    ${common_args}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake")
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 900)

# A second, shared build costs a build of the modules and tools (minutes): once, in the plain pass
# (not under the sanitizers, nor when this build is shared already).
if(NOT OLSA_SANITIZE AND NOT BUILD_SHARED_LIBS)
  add_test(NAME install.shared_consumer
    COMMAND "${CMAKE_COMMAND}"
      "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/shared"
      "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
      "-DTOOLS=olsa_reconstruct|olsa_evaluate|olsa_triangulate|olsa_tiles"
      ${common_args}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/shared_build.cmake")
  set_tests_properties(install.shared_consumer PROPERTIES LABELS install TIMEOUT 1800 RUN_SERIAL ON)
endif()
