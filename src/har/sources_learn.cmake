# har learning: classifier factory, SVM (LIBSVM), ANN, PCA, sequential feature selection.
target_sources(isense PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/classifier.cpp
  ${CMAKE_CURRENT_LIST_DIR}/learn_common.cpp
  ${CMAKE_CURRENT_LIST_DIR}/libsvm_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/svm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ann.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pca.cpp
  ${CMAKE_CURRENT_LIST_DIR}/feature_selection.cpp
  ${CMAKE_CURRENT_LIST_DIR}/subset_evaluators.cpp
)
