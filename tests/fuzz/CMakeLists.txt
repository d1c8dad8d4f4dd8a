# libFuzzer targets (clang only): configure a separate build with
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DANIMAT_BUILD_FUZZERS=ON
# Only the parsers and what they need are compiled, with ASan and UBSan.
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)

add_library(animat_fuzz_parsers STATIC
  ${PROJECT_SOURCE_DIR}/engine/config/config_schema.cc
  ${PROJECT_SOURCE_DIR}/engine/config/experiment.cc
  ${PROJECT_SOURCE_DIR}/base/atomic_file.cc
  ${PROJECT_SOURCE_DIR}/genome/genome.cc
  ${PROJECT_SOURCE_DIR}/genome/genome_element.cc
  ${PROJECT_SOURCE_DIR}/genome/genome_file.cc
  ${PROJECT_SOURCE_DIR}/genome/genome_units.cc
  ${PROJECT_SOURCE_DIR}/genome/grn_network.cc
  ${PROJECT_SOURCE_DIR}/base/yaml_reader.cc)
target_include_directories(animat_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(animat_fuzz_parsers PUBLIC Eigen3::Eigen fmt::fmt yaml-cpp)
target_compile_options(animat_fuzz_parsers PUBLIC -fsanitize=fuzzer-no-link,address,undefined -g -O1)

foreach(target fuzz_experiment fuzz_genome)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE animat_fuzz_parsers)
  target_compile_options(${target} PRIVATE ${fuzz_flags})
  target_link_options(${target} PRIVATE ${fuzz_flags})
endforeach()
