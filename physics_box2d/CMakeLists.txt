# physics_box2d/: the Box2D 2.4.1 backend. Box2D headers stay inside this folder.
add_library(animat_physics_box2d STATIC box2d_backend.cc)
target_link_libraries(animat_physics_box2d PUBLIC animat_model PRIVATE box2d::box2d)
