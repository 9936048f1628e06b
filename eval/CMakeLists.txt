# crowdsight::eval — ground truth scoring, batch experiments, reports (OpenCV rendering).
add_library(crowdsight_eval
  src/placeholder.cpp
  src/dataset_map.cpp
)
add_library(crowdsight::eval ALIAS crowdsight_eval)
target_include_directories(crowdsight_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crowdsight_eval PUBLIC crowdsight::sim crowdsight::predictor
                      PRIVATE ${OpenCV_LIBS} TBB::tbb crowdsight_warnings)
