# core: grids, distance transform and sampler, rasterization.
isense_add_test(core_grid_tests
  ${CMAKE_CURRENT_LIST_DIR}/grid_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/distance_transform_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/raster_test.cpp
)
