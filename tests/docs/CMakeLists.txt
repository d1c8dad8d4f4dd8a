# The figures the documentation quotes that a command reproduces in under a minute, each checked
# against the pages (check_figures.py; docs/figures.md lists them and the longer ones).
find_program(animat_docs_python NAMES python3)
if(animat_docs_python)
  set(figures_script ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${figures_script})
  execute_process(COMMAND ${animat_docs_python} ${figures_script} --animat animat --list
                  OUTPUT_VARIABLE figure_ids OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" figure_ids "${figure_ids}")
  foreach(id IN LISTS figure_ids)
    add_test(NAME docs.${id}
             COMMAND ${animat_docs_python} ${figures_script} --animat $<TARGET_FILE:animat>
                     --only ${id})
    set_tests_properties(docs.${id} PROPERTIES LABELS docs TIMEOUT 300)
  endforeach()
  add_test(NAME docs.an_edited_figure_fails
           COMMAND ${animat_docs_python} ${figures_script} --animat $<TARGET_FILE:animat>
                   --self-test)
  set_tests_properties(docs.an_edited_figure_fails PROPERTIES LABELS docs TIMEOUT 300)
endif()
