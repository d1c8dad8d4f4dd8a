add_executable(base_tests atomic_file_test.cc)
target_link_libraries(base_tests PRIVATE animat_base GTest::gtest_main)
animat_tests(base_tests SANITIZE)
