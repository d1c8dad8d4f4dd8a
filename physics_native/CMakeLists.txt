# physics_native/: the native quadratic-drag spring solver behind the backend interface.
add_library(animat_physics_native STATIC native_solver.cc native_forces.cc native_drag_solve.cc)
target_link_libraries(animat_physics_native PUBLIC animat_model)
# The lane loops are marked `omp simd`: GCC unrolls a loop of four fixed lanes and then leaves it
# scalar where it holds a condition.
target_compile_options(animat_physics_native PRIVATE -fopenmp-simd)
