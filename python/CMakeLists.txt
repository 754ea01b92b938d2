# The Python extension olsa: an adapter above surface and evaluation, like the tools, whose option
# tables and reports it reuses (olsa_tools_common). Built into <build>/python; the tests put that
# directory on PYTHONPATH.
pybind11_add_module(olsa_python MODULE
  src/arrays.cpp
  src/evaluate.cpp
  src/keywords.cpp
  src/module.cpp
  src/reconstruct.cpp)
set_target_properties(olsa_python PROPERTIES OUTPUT_NAME olsa LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
target_compile_definitions(olsa_python PRIVATE OLSA_VERSION="${PROJECT_VERSION}")
target_link_libraries(olsa_python PRIVATE olsa_tools_common olsa::surface olsa::evaluation olsa::io)
olsa_target_warnings(olsa_python)

set(OLSA_INSTALL_PYTHONDIR "lib/python3/dist-packages" CACHE STRING "Where cmake --install puts the Python extension")
install(TARGETS olsa_python LIBRARY DESTINATION "${OLSA_INSTALL_PYTHONDIR}")
