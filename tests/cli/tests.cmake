isense_add_test(cli_tests ${CMAKE_CURRENT_LIST_DIR}/cli_test.cpp ${CMAKE_CURRENT_LIST_DIR}/har_cli_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/imu_cli_test.cpp ${CMAKE_CURRENT_LIST_DIR}/sonar_cli_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/map_fit_cli_test.cpp ${CMAKE_CURRENT_LIST_DIR}/pdr_cli_test.cpp)
add_dependencies(cli_tests isense_cli)
