add_executable(genome_tests genome_file_test.cc genome_operators_test.cc genome_units_test.cc
  grn_affinity_test.cc grn_batch_test.cc grn_viability_test.cc)
target_link_libraries(genome_tests PRIVATE animat_genome GTest::gtest_main)
animat_tests(genome_tests SANITIZE)
