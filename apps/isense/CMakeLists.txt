add_executable(isense_cli
  main.cpp
  cli_common.cpp
  cmd_map.cpp
  cmd_map_fit.cpp
  cmd_map_tune.cpp
  cmd_map_reproduce.cpp
  cmd_har.cpp
  har_json.cpp
  har_stream.cpp
  cmd_demo.cpp
  cmd_report.cpp
  cmd_pdr.cpp
  cmd_imu.cpp
  cmd_sonar.cpp
)
set_target_properties(isense_cli PROPERTIES OUTPUT_NAME isense)
target_link_libraries(isense_cli PRIVATE isense::isense isense_warnings CLI11::CLI11
                      nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(isense_cli PRIVATE ISENSE_VERSION="${PROJECT_VERSION}")
install(TARGETS isense_cli EXPORT isenseTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
