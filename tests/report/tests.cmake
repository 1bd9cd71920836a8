# report: every figure as SVG and PNG, input validation, atomic writes, PLplot guards.
isense_add_test(report_tests
  ${CMAKE_CURRENT_LIST_DIR}/line_plot_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scatter_plot_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/raster_image_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/confusion_matrix_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bar_chart_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plot_session_test.cpp
)
# plot_session_test calls PLplot itself (plexit, plabort) to check the guards.
pkg_check_modules(ISENSE_PLPLOT_C REQUIRED IMPORTED_TARGET plplot)
target_link_libraries(report_tests PRIVATE PkgConfig::PLPLOT PkgConfig::ISENSE_PLPLOT_C)
