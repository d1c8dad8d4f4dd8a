# physics_native/: the native quadratic-drag spring solver behind the backend interface.
add_library(animat_physics_native STATIC native_backend.cc native_cycle_solve.cc native_drag_solve.cc native_forces.cc native_gather.cc
  native_lanes.cc native_outline_solve.cc)
target_link_libraries(animat_physics_native PUBLIC animat_model)
