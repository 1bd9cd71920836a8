# core: grids, exact Euclidean distance transform and its sampler, rasterization.
target_sources(isense PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/distance_transform.cpp
  ${CMAKE_CURRENT_LIST_DIR}/distance_sampler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/raster.cpp
)
