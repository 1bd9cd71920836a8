# har learning: classifier factory and options, SVM, ANN, PCA, sequential feature selection.
isense_add_test(har_learn_tests
  ${CMAKE_CURRENT_LIST_DIR}/learn_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/svm_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ann_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pca_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/feature_selection_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/learn_timing_test.cpp)
# svm_test.cpp trains LIBSVM directly to check our decision values against svm_predict_values.
target_include_directories(har_learn_tests PRIVATE ${LIBSVM_INCLUDE_DIR})
target_link_libraries(har_learn_tests PRIVATE ${LIBSVM_LIBRARY})
