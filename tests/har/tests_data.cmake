# har data: loading (directory, archives, per-subject archives, bad inputs) and features.
isense_add_test(har_data_tests
  ${CMAKE_CURRENT_LIST_DIR}/dataset_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/features_test.cpp)
# The tests write small archives with libarchive to exercise the reader's error paths.
target_link_libraries(har_data_tests PRIVATE LibArchive::LibArchive)
