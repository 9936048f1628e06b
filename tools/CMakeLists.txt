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
# CLI11 2.1 is header-only and costs ~8 s per source that includes it (every verb, every diag tool).
# Precompiled, GCC 12 inlines std::string differently and raises its known false positives on
# char_traits' memcpy (GCC bug 105329's family): off for these thin front ends only.
target_precompile_headers(crowdsight PRIVATE <CLI/CLI.hpp> <Eigen/Core> <filesystem> <string> <vector>)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(crowdsight PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
endif()
target_link_libraries(crowdsight PRIVATE crowdsight::eval crowdsight::sim crowdsight::predictor CLI11::CLI11
                      crowdsight_warnings)

if(CROWDSIGHT_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_sim.cpp)
  add_subdirectory(bench)
endif()

# `cmake --install` installs the CLI too (component crowdsight_cli; the library is crowdsight_predictor).
install(TARGETS crowdsight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT crowdsight_cli)

# The measurement tools (not part of the protocol; off in the asan preset, which only runs the suite), one
# source each in tools/diag/ sharing diag_options.hpp:
#   incorrect - where the wrong predictions come from (issue 11)
#   triggers  - where the turning-angle triggers go, stage by stage, on a scenario or a replay (issue 11, ETH)
#   fusion    - why fusion loses hidden-space AP and recall (issue 11)
#   geometry  - where kept estimates land relative to the true cause of the swerve (issue 11)
#   nav       - who, when and how the navigation benchmark's robot collides (issue 12)
#   ceiling   - where the hidden-space AP is lost between the ceiling of people-as-sensors and the predictor
#   combine   - how much any combination of the predictor's costmap and the LiDAR memory could give
if(CROWDSIGHT_BUILD_DIAG)
  foreach(tool incorrect triggers fusion geometry nav ceiling combine)
    add_executable(crowdsight-diag-${tool} diag/diag_${tool}.cpp)
    target_link_libraries(crowdsight-diag-${tool} PRIVATE crowdsight::eval crowdsight::sim crowdsight::predictor
                          CLI11::CLI11 crowdsight_warnings)
    target_precompile_headers(crowdsight-diag-${tool} REUSE_FROM crowdsight)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(crowdsight-diag-${tool} PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
    endif()
  endforeach()
endif()
