# mapfit: curves fitted to map points, active snake contours and Kohonen SOM (Sec. 2.2.2–2.2.3).
target_sources(isense PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/snake.cpp
  ${CMAKE_CURRENT_LIST_DIR}/snake_respace.cpp
  ${CMAKE_CURRENT_LIST_DIR}/snake_potential.cpp
  ${CMAKE_CURRENT_LIST_DIR}/snake_error.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cyclic_banded.cpp
  ${CMAKE_CURRENT_LIST_DIR}/som.cpp)
