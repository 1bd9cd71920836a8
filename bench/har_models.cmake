# har models: one 10-fold P-fold run per classifier on a 9,120 × 30 synthetic set.
isense_add_bench(har_models_benchmark ${CMAKE_CURRENT_LIST_DIR}/har_models_benchmark.cpp)
