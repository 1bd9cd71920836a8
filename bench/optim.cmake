isense_add_bench(optim_benchmark ${CMAKE_CURRENT_LIST_DIR}/optim_benchmark.cpp)
