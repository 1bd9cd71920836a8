# har data: loading the Daily and Sports Activities data set, feature extraction (Sec. 4.3).
target_sources(isense PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/archive_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/segment_parser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/member_layout.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dataset.cpp
  ${CMAKE_CURRENT_LIST_DIR}/spectrum.cpp
  ${CMAKE_CURRENT_LIST_DIR}/features.cpp
)
# Where full_data_path() looks by default ($ISENSE_DSA_DIR overrides it at run time).
target_compile_definitions(isense PRIVATE
  ISENSE_DEFAULT_DSA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/daily-sports-activities")
