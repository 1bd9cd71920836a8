isense_add_bench(har_pfold_benchmark ${CMAKE_CURRENT_LIST_DIR}/har_pfold_benchmark.cpp)
