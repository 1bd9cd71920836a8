# har tests, one executable per part.
include(${CMAKE_CURRENT_LIST_DIR}/tests_data.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/tests_learn.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/tests_models.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/tests_eval.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/tests_beyond.cmake)
