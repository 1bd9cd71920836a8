# har models: bdm, rba, lsm, knn, dtw1, dtw2.
isense_add_test(har_models_tests
  ${CMAKE_CURRENT_LIST_DIR}/models_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dtw_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/models_io_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/models_accuracy_test.cpp)
