# python/: `import animat`, the library's experiments, genomes, evaluation, assay and replay from
# Python (docs/python.md). Built into the package build/python/animat/, its plugins in it.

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

# The package build/python/animat/: __init__.py, the extension _animat (the first-party parts
# built in) and its stubs. pip (setup.py) and `cmake --install` take this folder as it is.
set(animat_package ${CMAKE_CURRENT_BINARY_DIR}/animat)
pybind11_add_module(animat_python MODULE NO_EXTRAS animat_module.cc bind_batch.cc bind_genomes.cc
  bind_inputs.cc bind_runs.cc interrupt.cc module_parts.cc option_args.cc)
target_link_libraries(animat_python PRIVATE animat_flags animat_plugins animat_view animat_studies animat_evolution
  ${CMAKE_DL_LIBS})
target_compile_definitions(animat_python PRIVATE ANIMAT_VERSION="${PROJECT_VERSION}")
set_target_properties(animat_python PROPERTIES OUTPUT_NAME _animat
  LIBRARY_OUTPUT_DIRECTORY ${animat_package})
configure_file(animat/__init__.py.in ${animat_package}/__init__.py @ONLY)
configure_file(animat/__init__.pyi ${animat_package}/__init__.pyi COPYONLY)
configure_file(animat/py.typed ${animat_package}/py.typed COPYONLY)

# `cmake --install`: the package into ANIMAT_PYTHON_INSTALL_DIR under the prefix (default: the
# interpreter's folder of site packages, relative; Debian's python3 reads /usr/local/lib/
# python3.X/dist-packages).
if(Python3_SITEARCH MATCHES "dist-packages")
  set(animat_site dist-packages)
else()
  set(animat_site site-packages)
endif()
set(ANIMAT_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${animat_site}
    CACHE STRING "Where `cmake --install` puts the animat package, under the prefix")
install(DIRECTORY ${animat_package} DESTINATION ${ANIMAT_PYTHON_INSTALL_DIR} COMPONENT python
  PATTERN "__pycache__" EXCLUDE)

if(ANIMAT_BUILD_TESTS)
  set(python_env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1
    ANIMAT_BINARY=$<TARGET_FILE:animat>)
  add_test(NAME python.module
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_animat.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.module PROPERTIES LABELS python ENVIRONMENT "${python_env}"
    TIMEOUT 300)
  foreach(suite IN ITEMS options batch package interrupt)
    add_test(NAME python.${suite}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${suite}.py -v)
    set_tests_properties(python.${suite} PROPERTIES LABELS python ENVIRONMENT "${python_env}"
      TIMEOUT 300)
  endforeach()
  # pip into a new venv, driving this build (python/tests/pip_install.sh), and cmake --install.
  add_test(NAME python.pip_install
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE})
  add_test(NAME python.cmake_install
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/cmake_install.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE} ${ANIMAT_PYTHON_INSTALL_DIR})
  set_tests_properties(python.pip_install python.cmake_install PROPERTIES LABELS python
    TIMEOUT 600 RESOURCE_LOCK animat_build_tree)
  # A genetic algorithm in Python over evaluate_many, small.
  add_test(NAME python.example_ga
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/ga_evaluate_many.py
                   --population 8 --generations 3 --threads 2 --check)
  set_tests_properties(python.example_ga PROPERTIES LABELS python ENVIRONMENT "${python_env}"
    TIMEOUT 300)
  # The worked example: a short evolution by build/animat, then its champion from Python.
  add_test(NAME python.example_evolve_and_plot
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/evolve_and_plot.py
                   --animat $<TARGET_FILE:animat>
                   ${PROJECT_BINARY_DIR}/test_artefacts/evolve_and_plot.png)
  set_tests_properties(python.example_evolve_and_plot PROPERTIES LABELS python
    ENVIRONMENT "${python_env}" SKIP_RETURN_CODE 77 TIMEOUT 300)
  # A robustness sweep of a shipped turner, plotted; its first size is the intact assay.
  add_test(NAME python.example_robustness
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/robustness_sweep.py
                   ${PROJECT_BINARY_DIR}/test_artefacts/robustness.png
                   --sweep perturbation.broken_springs=0,2 --draws 2 --placements 4 --check
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.example_robustness PROPERTIES LABELS python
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
