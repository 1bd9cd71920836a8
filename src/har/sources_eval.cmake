# har evaluation: pipeline, validation, experiments, model files.
target_sources(isense PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/validation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pipeline.cpp
  ${CMAKE_CURRENT_LIST_DIR}/evaluation.cpp
)
