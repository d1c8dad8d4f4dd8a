# base/: project-wide helpers below every other folder: input errors, the YAML reader, atomic
# files, seeded random numbers, statistics.
add_library(animat_base STATIC atomic_file.cc lane_dispatch.cc statistics.cc yaml_reader.cc)
target_link_libraries(animat_base PUBLIC animat_flags fmt::fmt yaml-cpp)
