isense_add_test(core_tests
  ${CMAKE_CURRENT_LIST_DIR}/error_criterion_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/csv_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kdtree_test.cpp)
include(${CMAKE_CURRENT_LIST_DIR}/tests_grid.cmake)
