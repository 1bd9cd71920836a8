# har benchmarks; scripts/run-bench.sh lists them with their peers.
isense_add_bench(har_features_benchmark ${CMAKE_CURRENT_LIST_DIR}/har_features_benchmark.cpp)
isense_add_bench(har_beyond_benchmark ${CMAKE_CURRENT_LIST_DIR}/har_beyond_benchmark.cpp)
