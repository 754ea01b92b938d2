# cmake -P script run by the install tests (see CMakeLists.txt for the variables): installs the
# build OLSA_BINARY_DIR into a scratch prefix, checks what is installed (headers, the CMake package,
# olsa.pc, the tools in bin/, with SHARED the libraries' SONAME and version), then builds and runs
# a small consumer against it twice: with find_package(olsa CONFIG REQUIRED) and with pkg-config.
cmake_minimum_required(VERSION 3.16)

string(REPLACE "|" ";" TOOLS "${TOOLS}")  # the tools' names, |-separated
set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
file(REMOVE_RECURSE "${prefix}" "${consumer_build}")

function(run)
  message(STATUS "+ ${ARGN}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}")
  endif()
endfunction()

# Runs a consumer executable; it must succeed and print the triangulation's 2 triangles.
function(check_consumer exe)
  execute_process(COMMAND "${exe}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${exe}: ${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${exe} exited with ${rc}")
  endif()
  if(NOT out MATCHES "triangles: 2\n")
    message(FATAL_ERROR "unexpected output of ${exe}: ${out}")
  endif()
endfunction()

set(config_args "")
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()
run("${CMAKE_COMMAND}" --install "${OLSA_BINARY_DIR}" --prefix "${prefix}" ${config_args})

include(GNUInstallDirs)
set(libdir "${prefix}/${CMAKE_INSTALL_LIBDIR}")
set(installed "include/olsa/triangulation/triangulation.h" "include/olsa/geometry/predicates.h"
    "include/olsa/io/cloud_io.h" "${CMAKE_INSTALL_LIBDIR}/cmake/olsa/olsaConfig.cmake"
    "${CMAKE_INSTALL_LIBDIR}/cmake/olsa/olsaConfigVersion.cmake"
    "${CMAKE_INSTALL_LIBDIR}/cmake/olsa/olsaTargets.cmake" "${CMAKE_INSTALL_LIBDIR}/pkgconfig/olsa.pc"
    "${CMAKE_INSTALL_DATADIR}/doc/olsa/LICENSE")
foreach(tool IN LISTS TOOLS)
  list(APPEND installed "${CMAKE_INSTALL_BINDIR}/${tool}")
endforeach()
foreach(f IN LISTS installed)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

if(SHARED)
  # Every module: libolsa_<m>.so -> .so.<SOVERSION> -> .so.<VERSION>, the SONAME the middle name.
  foreach(module geometry mesh triangulation annealing segmentation stitching tiling io surface evaluation)
    set(lib "${libdir}/libolsa_${module}.so.${VERSION}")
    if(NOT EXISTS "${lib}" OR NOT EXISTS "${libdir}/libolsa_${module}.so.${SOVERSION}" OR NOT EXISTS "${libdir}/libolsa_${module}.so")
      message(FATAL_ERROR "libolsa_${module}.so, .so.${SOVERSION} and .so.${VERSION} are not all installed")
    endif()
    execute_process(COMMAND readelf -d "${lib}" OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0 OR NOT dynamic MATCHES "SONAME[^\n]*\\[libolsa_${module}\\.so\\.${SOVERSION}\\]")
      message(FATAL_ERROR "${lib}: no SONAME libolsa_${module}.so.${SOVERSION}:\n${dynamic}")
    endif()
  endforeach()
  # The installed tools run from bin/ and find their libraries through their RPATH.
  foreach(tool IN LISTS TOOLS)
    run("${prefix}/${CMAKE_INSTALL_BINDIR}/${tool}" -h)
  endforeach()
endif()

set(flags "")
set(sanitize "")
if(SANITIZE)
  # The installed libraries are instrumented; the consumer must link the runtimes too.
  set(sanitize -fsanitize=address,undefined)
  set(flags "-DCMAKE_CXX_FLAGS=${sanitize}" "-DCMAKE_EXE_LINKER_FLAGS=${sanitize}")
endif()
set(build_type "")
if(CONFIG)
  set(build_type "-DCMAKE_BUILD_TYPE=${CONFIG}")
endif()
run("${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE_DIR}" -B "${consumer_build}" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_C_COMPILER=${C_COMPILER}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
    ${build_type} ${flags})
run("${CMAKE_COMMAND}" --build "${consumer_build}" ${config_args})
check_consumer("${consumer_build}/consumer")

# The same consumer through pkg-config alone (static libraries: --static for their link order).
find_program(PKG_CONFIG pkg-config)
if(NOT PKG_CONFIG)
  message(FATAL_ERROR "pkg-config not found (scripts/setup.sh installs it)")
endif()
set(ENV{PKG_CONFIG_PATH} "${libdir}/pkgconfig")
set(static "")
if(NOT SHARED)
  set(static --static)
endif()
execute_process(COMMAND "${PKG_CONFIG}" --cflags --libs ${static} olsa OUTPUT_VARIABLE pc_flags RESULT_VARIABLE rc
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags --libs olsa failed")
endif()
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
set(rpath "")
if(SHARED)
  set(rpath "-Wl,-rpath,${libdir}")
endif()
run("${CXX_COMPILER}" -std=c++17 ${sanitize} "${CONSUMER_SOURCE_DIR}/main.cpp" -o "${consumer_build}/consumer_pkgconfig" ${pc_flags} ${rpath})
check_consumer("${consumer_build}/consumer_pkgconfig")
if(SHARED)
  message(STATUS "install consumer (shared libraries): ok")
else()
  message(STATUS "install consumer (static libraries): ok")
endif()
