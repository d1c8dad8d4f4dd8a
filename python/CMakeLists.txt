# python/: `import animat`, the library's experiments, genomes, evaluation, assay and replay from
# Python (docs/python.md). Built into build/python/, beside which the plugins are found.

# The interpreter must import numpy (the module's arrays). Without a choice given
# (-DPython3_EXECUTABLE=...), the python3 on PATH is taken if it has numpy, else Debian's.
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(animat_path_python NAMES python3 NO_CACHE)
  foreach(candidate IN ITEMS ${animat_path_python} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE rc
                    OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "Python interpreter of the animat module")
      break()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND)
  message(STATUS "animat Python module skipped: no Python 3 with development files and numpy "
                 "(Debian: python3-dev python3-numpy)")
  return()
endif()
# Only after Python3 is found: pybind11 then uses the same interpreter.
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "animat Python module skipped: pybind11 not found (Debian: pybind11-dev)")
  return()
endif()
message(STATUS "animat Python module: ${Python3_EXECUTABLE} (${Python3_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

pybind11_add_module(animat_python MODULE NO_EXTRAS animat_module.cc bind_inputs.cc
  bind_runs.cc module_parts.cc)
target_link_libraries(animat_python PRIVATE animat_flags animat_plugins animat_view animat_evolution
  ${CMAKE_DL_LIBS})
target_compile_definitions(animat_python PRIVATE ANIMAT_VERSION="${PROJECT_VERSION}")
set_target_properties(animat_python PROPERTIES OUTPUT_NAME animat
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The module finds the first-party plugins in the folder above its own (build/).
add_dependencies(animat_python animat_first_party_plugins)

if(ANIMAT_BUILD_TESTS)
  set(python_env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1
    ANIMAT_BINARY=$<TARGET_FILE:animat>)
  add_test(NAME python.module
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_animat.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.module PROPERTIES LABELS python ENVIRONMENT "${python_env}"
    TIMEOUT 300)
  # The worked example: a short evolution by build/animat, then its champion from Python.
  add_test(NAME python.example_evolve_and_plot
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/evolve_and_plot.py
                   --animat $<TARGET_FILE:animat>
                   ${PROJECT_BINARY_DIR}/test_artefacts/evolve_and_plot.png)
  set_tests_properties(python.example_evolve_and_plot PROPERTIES LABELS python
    ENVIRONMENT "${python_env}" SKIP_RETURN_CODE 77 TIMEOUT 300)
  # The shipped body file of the two-dimensional adult is what the example writes.
  add_test(NAME python.example_grown_body
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/grown_body.py
                   experiments/genomes/embryo2d_2253.yaml experiments/crossval_embryo2d.yaml
                   experiments/bodies/embryo2d_2253_adult.yaml --check
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.example_grown_body PROPERTIES LABELS python
    ENVIRONMENT "${python_env}" TIMEOUT 120)
endif()
