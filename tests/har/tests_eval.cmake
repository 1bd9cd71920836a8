isense_add_test(har_eval_tests ${CMAKE_CURRENT_LIST_DIR}/evaluation_test.cpp)
