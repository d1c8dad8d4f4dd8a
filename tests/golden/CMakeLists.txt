# The same bits in every build (golden_hashes.txt).
add_executable(golden_tests golden_test.cc)
target_link_libraries(golden_tests PRIVATE animat_first_party animat_evolution GTest::gtest_main)
target_compile_definitions(golden_tests PRIVATE ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
animat_tests(golden_tests SANITIZE)
