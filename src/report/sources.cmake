# report: figures (line, scatter, raster image, confusion matrix, bar chart) on PLplot.
target_sources(isense PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/plot_session.cpp
  ${CMAKE_CURRENT_LIST_DIR}/validate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/draw.cpp
  ${CMAKE_CURRENT_LIST_DIR}/line_plot.cpp
)
