# The crowdsight CLI: one file per verb, registered in main.cpp.
add_executable(crowdsight
  crowdsight/main.cpp
  crowdsight/cmd_validate.cpp
  crowdsight/cmd_run.cpp
  crowdsight/cmd_predict.cpp
  crowdsight/cmd_replay.cpp
  crowdsight/cmd_batch.cpp
  crowdsight/cmd_merge.cpp
  crowdsight/cmd_report.cpp
  crowdsight/cli_support.cpp
  crowdsight/cmd_suite.cpp
  crowdsight/cmd_walkers.cpp
)
target_include_directories(crowdsight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/crowdsight)
target_link_libraries(crowdsight PRIVATE crowdsight::eval crowdsight::sim crowdsight::predictor CLI11::CLI11
                      crowdsight_warnings)

if(CROWDSIGHT_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_sim.cpp)
  add_subdirectory(bench)
endif()

# `cmake --install` installs the CLI too (component crowdsight_cli; the library is crowdsight_predictor).
install(TARGETS crowdsight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT crowdsight_cli)

# The measurement tools (not part of the protocol; off in the asan preset, which only runs the suite).
if(CROWDSIGHT_BUILD_DIAG)
  # Measurement tool (issue 11): where the wrong predictions come from (tools/diag/diag_incorrect.cpp).
  add_executable(crowdsight-diag-incorrect diag/diag_incorrect.cpp)
  target_link_libraries(crowdsight-diag-incorrect PRIVATE crowdsight::eval crowdsight::sim crowdsight::predictor
                        CLI11::CLI11 crowdsight_warnings)

  # Measurement tool (issue 11, ETH): where the turning-angle triggers go, stage by stage, on a simulated
  # scenario or a replay (tools/diag/diag_triggers.cpp).
  add_executable(crowdsight-diag-triggers diag/diag_triggers.cpp)
  target_link_libraries(crowdsight-diag-triggers PRIVATE crowdsight::eval crowdsight::sim crowdsight::predictor
                        CLI11::CLI11 crowdsight_warnings)

  # Measurement tool (issue 11): why fusion loses hidden-space AP and recall (tools/diag/diag_fusion.cpp).
  add_executable(crowdsight-diag-fusion diag/diag_fusion.cpp)
  target_link_libraries(crowdsight-diag-fusion PRIVATE crowdsight::eval crowdsight::sim crowdsight::predictor
                        CLI11::CLI11 crowdsight_warnings)

  # Measurement tool (issue 11): where kept estimates land relative to the true cause of the swerve
  # (tools/diag/diag_geometry.cpp).
  add_executable(crowdsight-diag-geometry diag/diag_geometry.cpp)
  target_link_libraries(crowdsight-diag-geometry PRIVATE crowdsight::eval crowdsight::sim crowdsight::predictor
                        CLI11::CLI11 crowdsight_warnings)

  # Measurement tool (issue 12): who, when and how the navigation benchmark's robot collides
  # (tools/diag/diag_nav.cpp).
  add_executable(crowdsight-diag-nav diag/diag_nav.cpp)
  target_link_libraries(crowdsight-diag-nav PRIVATE crowdsight::eval crowdsight::sim crowdsight::predictor
                        CLI11::CLI11 crowdsight_warnings)
endif()
