# crowdsight::sensor_types — pose, scan, tracks: what the simulator produces and the predictor
# consumes (header-only, Eigen only). Installed with the predictor.
add_library(crowdsight_sensor_types INTERFACE)
add_library(crowdsight::sensor_types ALIAS crowdsight_sensor_types)
set_target_properties(crowdsight_sensor_types PROPERTIES EXPORT_NAME sensor_types)
target_include_directories(crowdsight_sensor_types INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(crowdsight_sensor_types INTERFACE Eigen3::Eigen)
target_compile_features(crowdsight_sensor_types INTERFACE cxx_std_20)

# crowdsight::predictor — the people-as-sensors pipeline. Depends on Eigen and nanoflann only.
add_library(crowdsight_predictor
  src/track_window.cpp
  src/noisy_estimates.cpp
  src/gaussian_shape.cpp
  src/sector_clearing.cpp
  src/kalman_fusion.cpp
  src/cost.cpp
  src/costmap.cpp
  src/predictor.cpp
  src/visible_space.cpp
  src/predictor_def.cpp
)
add_library(crowdsight::predictor ALIAS crowdsight_predictor)
set_target_properties(crowdsight_predictor PROPERTIES EXPORT_NAME predictor OUTPUT_NAME crowdsight_predictor
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(crowdsight_predictor PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(crowdsight_predictor PUBLIC crowdsight_sensor_types Eigen3::Eigen PRIVATE nanoflann::nanoflann
                      $<BUILD_INTERFACE:crowdsight_warnings>)
target_compile_features(crowdsight_predictor PUBLIC cxx_std_20)

install(TARGETS crowdsight_predictor crowdsight_sensor_types EXPORT crowdsightTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT crowdsight_predictor
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT crowdsight_predictor)
install(DIRECTORY include/crowdsight/predictor DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/crowdsight
        COMPONENT crowdsight_predictor)
install(FILES include/crowdsight/sensor_types.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/crowdsight
        COMPONENT crowdsight_predictor)
