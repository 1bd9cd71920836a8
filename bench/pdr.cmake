isense_add_bench(pdr_benchmark ${CMAKE_CURRENT_LIST_DIR}/pdr_benchmark.cpp)
