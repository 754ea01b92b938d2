# The Python binding's tests: pytest through ctest, one test a file, with the built extension on
# PYTHONPATH and the built tools to compare with.
set(_olsa_python_env
  "PYTHONPATH=$<TARGET_FILE_DIR:olsa_python>"
  "PYTHONDONTWRITEBYTECODE=1"
  "OLSA_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "OLSA_RECONSTRUCT=$<TARGET_FILE:olsa_reconstruct>"
  "OLSA_EVALUATE=$<TARGET_FILE:olsa_evaluate>")
if(OLSA_SANITIZE)
  # An instrumented extension needs the ASan runtime loaded first; the interpreter's own
  # allocations are not olsa's leaks.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _olsa_libasan
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _olsa_python_env "LD_PRELOAD=${_olsa_libasan}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
foreach(name reconstruct evaluate)
  add_test(NAME python.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py")
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${_olsa_python_env}" LABELS python TIMEOUT 600)
endforeach()
