# The `rhap` Python module (pybind11, docs/python.md), built against Debian's /usr/bin/python3
# (whose numpy, scipy and pytest the tests use) unless Python3_EXECUTABLE says otherwise.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the rhap module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "rhap: pybind11 or the Python 3 headers not found; the Python module is skipped "
                 "(apt-get install pybind11-dev python3-dev)")
  return()
endif()
if(RHAP_SANITIZE)  # an ASan-instrumented module does not load into a plain python3
  message(STATUS "rhap: the Python module is skipped in sanitizer builds")
  return()
endif()
message(STATUS "rhap: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

# NO_EXTRAS: no link-time optimisation (the link stays short on a 2-core machine).
pybind11_add_module(rhap_python MODULE NO_EXTRAS rhap_module.cc bind_distance.cc bind_planning.cc
                    bind_prediction.cc bind_sim.cc)
set_target_properties(rhap_python PROPERTIES OUTPUT_NAME rhap LIBRARY_OUTPUT_DIRECTORY
                                                               ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(rhap_python PRIVATE rhap rhap_options)
target_compile_definitions(rhap_python PRIVATE RHAP_VERSION="${PROJECT_VERSION}")

# Installed where Debian's python3 looks: /usr/lib/python3/dist-packages under the /usr prefix,
# lib/python3.X/dist-packages under any other (e.g. /usr/local, on Debian's default sys.path).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(RHAP_PYTHON_DEFAULT_DIR lib/python3/dist-packages)
else()
  set(RHAP_PYTHON_DEFAULT_DIR
      lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(RHAP_PYTHON_INSTALL_DIR ${RHAP_PYTHON_DEFAULT_DIR}
    CACHE STRING "Where the rhap Python module is installed (relative to the prefix)")
install(TARGETS rhap_python LIBRARY DESTINATION ${RHAP_PYTHON_INSTALL_DIR})

# pytest files, one ctest test each (python/tests/test_*.py; docs/python.md's examples run too).
if(RHAP_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy"
                  RESULT_VARIABLE RHAP_PYTEST_MISSING OUTPUT_QUIET ERROR_QUIET)
  if(RHAP_PYTEST_MISSING)
    message(STATUS "rhap: pytest or numpy missing for ${Python3_EXECUTABLE}; the Python tests "
                   "are skipped (apt-get install python3-pytest python3-numpy python3-scipy)")
  else()
    file(GLOB RHAP_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(test ${RHAP_PY_TESTS})
      get_filename_component(name ${test} NAME_WE)
      add_test(NAME python.${name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(
        python.${name}
        PROPERTIES ENVIRONMENT
                   "PYTHONPATH=$<TARGET_FILE_DIR:rhap_python>;RHAP_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
                   TIMEOUT 120)
    endforeach()
  endif()
endif()
