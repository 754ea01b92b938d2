# The Python binding's tests: pytest through ctest, one test a file, with the built extension on
# PYTHONPATH and the built tools to compare with.
set(_olsa_python_env
  "PYTHONPATH=$<TARGET_FILE_DIR:olsa_python>"
  "PYTHONDONTWRITEBYTECODE=1"
  "OLSA_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "OLSA_RECONSTRUCT=$<TARGET_FILE:olsa_reconstruct>"
  "OLSA_EVALUATE=$<TARGET_FILE:olsa_evaluate>")
if(OLSA_SANITIZE)
  # An instrumented extension in an uninstrumented python: the ASan runtime must come first, and
  # libstdc++ must be loaded at start-up for ASan's __cxa_throw interceptor (else the first C++
  # exception aborts). The interpreter's own allocations are not olsa's leaks.
  foreach(lib libasan.so libstdc++.so)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${lib} OUTPUT_VARIABLE _olsa_lib
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND _olsa_preload "${_olsa_lib}")
  endforeach()
  string(JOIN " " _olsa_preload ${_olsa_preload})
  list(APPEND _olsa_python_env "LD_PRELOAD=${_olsa_preload}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
foreach(name reconstruct evaluate)
  add_test(NAME python.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py")
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${_olsa_python_env}" LABELS python TIMEOUT 600)
endforeach()
