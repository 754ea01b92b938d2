cmake_minimum_required(VERSION 3.16)
# C is enabled as well as C++: Debian 12's PCLConfig.cmake (through VTK/FLANN) fails at generate time
# without it.
project(olsa VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OLSA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OLSA_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(OLSA_BUILD_TOOLS "Build the command-line tools (needs PCL)" ON)
option(OLSA_WARNINGS_AS_ERRORS "Treat compiler warnings in olsa's own code as errors" OFF)
option(OLSA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OLSA_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
set(OLSA_BUILD_PYTHON AUTO CACHE STRING
  "Build the Python extension olsa (python/): ON, OFF or AUTO (ON when pybind11 and Python 3's development files are found)")
set_property(CACHE OLSA_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(olsaModule)

# BUILD_SHARED_LIBS=ON builds every module as a shared library (VERSION and SOVERSION: olsaModule);
# the installed tools then find them in ../lib next to bin/.
option(BUILD_SHARED_LIBS "Build the olsa modules as shared libraries" OFF)
if(BUILD_SHARED_LIBS AND NOT DEFINED CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

if(OLSA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The geometric core needs Eigen only; PCL is for the adapters (io, surface) and the tools.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.10 REQUIRED COMPONENTS common io search kdtree surface)

add_subdirectory(modules)
if(OLSA_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
include(olsaPython)
if(OLSA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(OLSA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(OLSA_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# --- CMake package: find_package(olsa CONFIG) -> olsa::olsa plus olsa::<module> -----------------
include(CMakePackageConfigHelpers)
set(OLSA_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/olsa")
install(EXPORT olsaTargets NAMESPACE olsa:: DESTINATION "${OLSA_INSTALL_CMAKEDIR}")
configure_package_config_file(cmake/olsaConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/olsaConfig.cmake"
  INSTALL_DESTINATION "${OLSA_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/olsaConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/olsaConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/olsaConfigVersion.cmake"
  DESTINATION "${OLSA_INSTALL_CMAKEDIR}")

# --- pkg-config: olsa.pc (every module; Requires the PCL modules by their Debian pkg-config names) ---
get_property(olsa_pc_modules GLOBAL PROPERTY OLSA_MODULES)
list(REVERSE olsa_pc_modules)  # top-down: the link order of static libraries
list(TRANSFORM olsa_pc_modules PREPEND "-l" OUTPUT_VARIABLE olsa_pc_libs)
string(JOIN " " OLSA_PC_LIBS ${olsa_pc_libs})
set(OLSA_PC_REQUIRES "pcl_common pcl_io pcl_kdtree pcl_search pcl_surface")
file(RELATIVE_PATH OLSA_PC_PREFIX_FROM_PCFILEDIR "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" OLSA_PC_PREFIX_FROM_PCFILEDIR "${OLSA_PC_PREFIX_FROM_PCFILEDIR}")
configure_file(cmake/olsa.pc.in "${CMAKE_CURRENT_BINARY_DIR}/olsa.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/olsa.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
install(FILES LICENSE DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/olsa")
