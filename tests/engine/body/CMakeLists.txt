add_executable(engine_body_tests body_simulation_test.cc diffusion_test.cc)
target_link_libraries(engine_body_tests PRIVATE animat_body animat_physics_native GTest::gtest_main)
animat_tests(engine_body_tests SANITIZE)

# Its own executable: it replaces the global operator new to count allocations.
add_executable(allocation_tests allocation_test.cc)
target_link_libraries(allocation_tests PRIVATE animat_config animat_physics_native GTest::gtest_main)
animat_tests(allocation_tests SANITIZE)
