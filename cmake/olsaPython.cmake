# Resolves OLSA_BUILD_PYTHON (AUTO, ON, OFF) and adds python/ when it is on. The extension links the
# tools' settings and report (olsa_tools_common), so it needs the tools. Under OLSA_SANITIZE its
# tests preload the ASan runtime into python (test/python/CMakeLists.txt).
set(_olsa_python_why "")
if(OLSA_BUILD_PYTHON STREQUAL "OFF")
  set(_olsa_python_why "OLSA_BUILD_PYTHON=OFF")
elseif(NOT OLSA_BUILD_TOOLS)
  set(_olsa_python_why "it needs the tools (OLSA_BUILD_TOOLS=OFF)")
else()
  # Debian's pybind11-dev, python3-numpy and python3-pytest belong to the system interpreter; a python
  # earlier on PATH (pyenv, a virtualenv) may lack them. -DPython3_EXECUTABLE=... chooses another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(NOT Python3_FOUND)
    set(_olsa_python_why "Python 3 with its development files (python3-dev) was not found")
  elseif(NOT pybind11_FOUND)
    set(_olsa_python_why "pybind11 (pybind11-dev) was not found")
  endif()
endif()

if(_olsa_python_why STREQUAL "")
  message(STATUS "olsa: Python extension on (${Python3_EXECUTABLE}, Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")
  add_subdirectory(python)
elseif(OLSA_BUILD_PYTHON STREQUAL "ON")
  message(FATAL_ERROR "olsa: OLSA_BUILD_PYTHON=ON, but ${_olsa_python_why}")
else()
  message(STATUS "olsa: Python extension off: ${_olsa_python_why}")
endif()
