# (filled by its module)
include(${CMAKE_CURRENT_LIST_DIR}/tests_grid.cmake)
