# SVG charts and body pictures, fitness plots, the replay recorder and the replay viewer page.
# The viewer page is compiled in; editing it re-runs this step.
set(viewer_html ${CMAKE_CURRENT_SOURCE_DIR}/replay_viewer.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${viewer_html})
file(READ ${viewer_html} ANIMAT_REPLAY_VIEWER_HTML)
configure_file(embedded_viewer.cc.in embedded_viewer.cc @ONLY)
add_library(animat_view STATIC body_svg.cc fitness_plot.cc replay.cc replay_html.cc trajectory_svg.cc
  replay_recorder.cc svg_chart.cc ${CMAKE_CURRENT_BINARY_DIR}/embedded_viewer.cc)
target_link_libraries(animat_view PUBLIC animat_evaluation)
