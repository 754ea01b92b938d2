# cmake -P script of install.shared_consumer: configures and builds SOURCE_DIR with
# BUILD_SHARED_LIBS=ON (modules and tools; no tests, benchmarks or fuzzers) in WORK_DIR/build,
# then runs install_and_consume.cmake on it with SHARED=ON.
cmake_minimum_required(VERSION 3.16)
set(build "${WORK_DIR}/build")
set(jobs "$ENV{OLSA_JOBS}")
if(NOT jobs)
  set(jobs 2)
endif()
foreach(step configure build)
  if(step STREQUAL "configure")
    set(command "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${build}" -G "${GENERATOR}" -DBUILD_SHARED_LIBS=ON
        "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" -DOLSA_BUILD_TESTS=OFF -DOLSA_BUILD_BENCHMARKS=OFF -DOLSA_BUILD_TOOLS=ON
        "-DCMAKE_C_COMPILER=${C_COMPILER}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
  else()
    set(command "${CMAKE_COMMAND}" --build "${build}" -j "${jobs}")
  endif()
  message(STATUS "+ ${command}")
  execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "shared build: ${step} failed (${rc}):\n${out}")
  endif()
endforeach()
set(OLSA_BINARY_DIR "${build}")
set(SHARED ON)
set(CONFIG "")
include("${CMAKE_CURRENT_LIST_DIR}/install_and_consume.cmake")
