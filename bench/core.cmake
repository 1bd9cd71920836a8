# core benchmarks; scripts/run-bench.sh lists them with their peers.
isense_add_bench(edt_benchmark ${CMAKE_CURRENT_LIST_DIR}/edt_benchmark.cpp)
isense_add_bench(error_criterion_benchmark ${CMAKE_CURRENT_LIST_DIR}/error_criterion_benchmark.cpp)
