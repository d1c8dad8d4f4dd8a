# The configuration schema, experiments and the embedded default experiment.
# The default experiment is compiled in; editing the YAML re-runs this step.
set(quick_yaml ${PROJECT_SOURCE_DIR}/experiments/quick.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${quick_yaml})
file(READ ${quick_yaml} ANIMAT_QUICK_YAML)
configure_file(embedded_experiments.cc.in embedded_experiments.cc @ONLY)
add_library(animat_config STATIC config_schema.cc experiment.cc
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_experiments.cc)
target_link_libraries(animat_config PUBLIC animat_body)
