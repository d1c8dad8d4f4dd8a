# physics_native/: the native quadratic-drag spring solver behind the backend interface.
add_library(animat_physics_native STATIC native_backend.cc native_batch.cc native_batch_forces.cc
  native_batch_solve.cc native_cycle_solve.cc native_drag_solve.cc native_forces.cc native_gather.cc
  native_lanes.cc native_outline_solve.cc)
target_link_libraries(animat_physics_native PUBLIC animat_model)
# The batched kernels are compiled without floating-point contraction: whether a*b + c becomes an
# FMA is the compiler's choice per expression and per loop shape, and every lane must round as
# the shared force laws do, at every batch width. Their lane loops are marked `omp simd`: GCC
# unrolls a loop of four fixed lanes and then leaves it scalar where it holds a condition.
set_source_files_properties(native_batch.cc native_batch_forces.cc native_batch_solve.cc
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fopenmp-simd")
