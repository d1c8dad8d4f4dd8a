# Cross-validation of the backends, the precision and stability studies, the turning analyses.
add_library(animat_studies STATIC crossval.cc precision_study.cc stability_study.cc
  robustness.cc turning_analysis.cc)
target_link_libraries(animat_studies PUBLIC animat_view PRIVATE spdlog::spdlog)
