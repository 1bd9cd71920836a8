# isense_add_bench(<name> <sources...>): a Google Benchmark program; scripts/run-bench.sh
# runs every one of them next to its peer.
function(isense_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE isense::isense isense_warnings benchmark::benchmark
                        nlohmann_json::nlohmann_json fmt::fmt)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${NANOFLANN_INCLUDE_DIR})
  target_compile_definitions(${name} PRIVATE ISENSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/mapfit.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sonar.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/imu.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/har.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/har_models.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/har_pfold.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/pdr.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/optim.cmake)
