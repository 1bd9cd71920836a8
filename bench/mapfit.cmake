isense_add_bench(mapfit_benchmark ${CMAKE_CURRENT_LIST_DIR}/mapfit_benchmark.cpp)
isense_add_bench(mapfit_grid_benchmark ${CMAKE_CURRENT_LIST_DIR}/mapfit_grid_benchmark.cpp)
