# olsa_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One library per module (static, or shared with BUILD_SHARED_LIBS=ON): target olsa_<name>, alias
# olsa::<name>, public headers in modules/<name>/include/olsa/<name>/, installed and exported into
# olsaTargets; OLSA_MODULES lists them bottom-up (the pkg-config file links them in reverse).
function(olsa_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target olsa_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(olsa::${name} ALIAS ${target})
  # Shared builds (BUILD_SHARED_LIBS): libolsa_<name>.so.<version> with the SONAME
  # libolsa_<name>.so.<major>.<minor> (before 1.0 a minor release may change the ABI).
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  olsa_target_warnings(${target})
  install(TARGETS ${target} EXPORT olsaTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY OLSA_MODULES ${target})
endfunction()

# Warnings for olsa's own code only (third-party headers are included as SYSTEM by their targets).
function(olsa_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  if(OLSA_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
