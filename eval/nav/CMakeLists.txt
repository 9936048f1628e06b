# crowdsight::nav — a dynamic-window local planner for the closed-loop benchmark (issue 12).
# Depends on Eigen and the predictor's plain types and costmap only: no Box2D, no sim/, no OpenCV.
add_library(crowdsight_nav STATIC
  src/planner.cpp
  src/distance_grid.cpp
  src/goal_field.cpp
)
add_library(crowdsight::nav ALIAS crowdsight_nav)
target_include_directories(crowdsight_nav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crowdsight_nav PUBLIC crowdsight::predictor Eigen3::Eigen PRIVATE crowdsight_warnings)
