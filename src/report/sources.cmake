# report: figures (line, scatter, raster image, confusion matrix, bar chart) on PLplot.
# Beside the C++ binding (PkgConfig::PLPLOT, found at the top level) the module calls
# PLplot's C API directly (plgDevs, plsabort, plsexit), which lives in libplplot.
pkg_check_modules(ISENSE_PLPLOT_C REQUIRED IMPORTED_TARGET plplot)
target_link_libraries(isense PRIVATE PkgConfig::ISENSE_PLPLOT_C)
target_sources(isense PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/plot_session.cpp
  ${CMAKE_CURRENT_LIST_DIR}/validate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/draw.cpp
  ${CMAKE_CURRENT_LIST_DIR}/layers.cpp
  ${CMAKE_CURRENT_LIST_DIR}/line_plot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scatter_plot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/raster_image.cpp
  ${CMAKE_CURRENT_LIST_DIR}/confusion_matrix.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bar_chart.cpp
)
