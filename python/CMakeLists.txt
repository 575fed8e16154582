# Python bindings (pybind11): `import mesh567`. Built for the first interpreter that has NumPy and pytest
# (MESH567_PYTHON, else /usr/bin/python3, else python3 on PATH): another python3 without them may come first
# on PATH, and a module built for it could neither be imported nor tested by Debian's python3-numpy.
set(MESH567_PYTHON "" CACHE FILEPATH "Python interpreter to build the bindings for (must have numpy and pytest)")
find_program(MESH567_PATH_PYTHON NAMES python3)
set(mesh567_python_found "")
foreach(candidate IN ITEMS ${MESH567_PYTHON} /usr/bin/python3 ${MESH567_PATH_PYTHON})
  if(NOT mesh567_python_found AND EXISTS ${candidate})
    execute_process(COMMAND ${candidate} -c "import numpy, pytest" RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
    if(status EQUAL 0)
      set(mesh567_python_found ${candidate})
    endif()
  endif()
endforeach()
if(NOT mesh567_python_found)
  message(WARNING "No python3 with numpy and pytest (Debian python3-numpy python3-pytest): bindings not built")
  return()
endif()

set(Python_EXECUTABLE ${mesh567_python_found})
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
message(STATUS "Python bindings for ${Python_EXECUTABLE} (${Python_VERSION})")

# A shared module links the static libraries, so their code must be position-independent.
set_target_properties(mesh567_core mesh567_optimized PROPERTIES POSITION_INDEPENDENT_CODE ON)
pybind11_add_module(mesh567_python MODULE NO_EXTRAS mesh567_module.cpp)
set_target_properties(mesh567_python PROPERTIES OUTPUT_NAME mesh567)
target_compile_options(mesh567_python PRIVATE ${MESH567_WARNINGS})
target_link_libraries(mesh567_python PRIVATE mesh567::mesh567)
target_compile_definitions(mesh567_python PRIVATE MESH567_VERSION="${PROJECT_VERSION}")

if(MESH567_BUILD_TESTS)
  add_test(NAME python_bindings
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_bindings PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:mesh567_python>;MESH567_CLI=$<TARGET_FILE:mesh567>;MESH567_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
