# har evaluation: pipeline, validation, experiments, model files.
target_sources(isense PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/validation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pipeline.cpp
  ${CMAKE_CURRENT_LIST_DIR}/evaluation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/experiments.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reproduction.cpp
  ${CMAKE_CURRENT_LIST_DIR}/roc.cpp
)
