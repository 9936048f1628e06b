# crowdsight::sim — Box2D world, reactive walkers, occluding LiDAR, tracker, scenario loading.
add_library(crowdsight_sim
  src/scenario_loader.cpp
  src/atomic_file.cpp
  src/dataset.cpp
  src/replay.cpp
  src/png_gray.cpp
  src/world.cpp
  src/walker.cpp
  src/navigation_grid.cpp
  src/social_force.cpp
  src/orca.cpp
  src/lidar.cpp
  src/tracker.cpp
  src/episode.cpp
)
add_library(crowdsight::sim ALIAS crowdsight_sim)
target_include_directories(crowdsight_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(PNG REQUIRED)  # map.png of recorded datasets (src/png_gray.cpp), Debian libpng-dev
target_link_libraries(crowdsight_sim PUBLIC crowdsight::sensor_types Eigen3::Eigen
                      PRIVATE box2d::box2d yaml-cpp PNG::PNG crowdsight_warnings)
