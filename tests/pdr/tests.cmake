isense_add_test(pdr_tests ${CMAKE_CURRENT_LIST_DIR}/pipeline_test.cpp)
