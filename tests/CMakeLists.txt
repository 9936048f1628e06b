include(GoogleTest)

# The test sources themselves are compiled at -O0 (the last -O wins): they are about a third of a build's
# compile time, -O0 saves 30 % of it against -O3, and they run little code of their own. The libraries and
# the CLI that the tests drive keep the preset's flags (-O3, or -O1 under the sanitizers), so what is tested
# is what ships. Under the sanitizers -Og: at -O0 the instrumented test loops (SimWorld's overlap check)
# cost more run time than the compile saves.
if(CROWDSIGHT_SANITIZE)
  set(CROWDSIGHT_TEST_OPT -Og)
else()
  set(CROWDSIGHT_TEST_OPT -O0)
endif()

# One precompiled header for every test: GoogleTest, Eigen and the standard headers the tests share cost
# ~2 s per test source to parse, and there are ~50 sources. Only system headers, so a change to our own
# headers never rebuilds it. crowdsight_test_pch carries the tests' compile flags (REUSE_FROM needs them).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_pch_anchor.cpp "// anchors the tests' precompiled header\n")
add_library(crowdsight_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch_anchor.cpp)
target_link_libraries(crowdsight_test_pch PRIVATE GTest::gtest GTest::gmock Eigen3::Eigen crowdsight_warnings)
target_compile_options(crowdsight_test_pch PRIVATE ${CROWDSIGHT_TEST_OPT})
# With std::string from a precompiled header GCC 12 inlines differently and raises its known false positives
# on char_traits' memcpy (the family of GCC bug 105329, as in tools/CMakeLists.txt).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(CROWDSIGHT_PCH_WARNINGS -Wno-array-bounds -Wno-stringop-overflow)
endif()
target_compile_options(crowdsight_test_pch PRIVATE ${CROWDSIGHT_PCH_WARNINGS})
target_precompile_headers(crowdsight_test_pch PRIVATE
  <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core>
  <algorithm> <array> <cmath> <cstdint> <cstdio> <cstdlib> <filesystem> <fstream> <map> <memory> <optional>
  <set> <sstream> <string> <vector>)

# crowdsight_test(NAME SOURCES a.cpp b.cpp LIBS lib...)
function(crowdsight_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock crowdsight_warnings)
  target_compile_options(${name} PRIVATE ${CROWDSIGHT_TEST_OPT})
  target_precompile_headers(${name} REUSE_FROM crowdsight_test_pch)
  target_compile_options(${name} PRIVATE ${CROWDSIGHT_PCH_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    CROWDSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CROWDSIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    CROWDSIGHT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  if(TARGET crowdsight)
    target_compile_definitions(${name} PRIVATE CROWDSIGHT_CLI="$<TARGET_FILE:crowdsight>")
    add_dependencies(${name} crowdsight)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${T_LABELS}")
endfunction()

# --- predictor: builds and tests alone (CROWDSIGHT_PREDICTOR_ONLY=ON) ---------------------------
foreach(stage window estimates clearing fusion cost pipeline v2 motion diagnostics)
  crowdsight_test(predictor_${stage}_test SOURCES predictor_${stage}_test.cpp LIBS crowdsight::predictor
                  LABELS predictor)
endforeach()
# predictor/README.md's example must compile and run: extract the block between the example markers.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/predictor/README.md)
file(READ ${PROJECT_SOURCE_DIR}/predictor/README.md _readme)
string(REGEX MATCH "<!-- example:begin[^\n]*\n```cpp\n(.*)```\n<!-- example:end -->" _match "${_readme}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "predictor/README.md: example block between <!-- example:begin/end --> not found")
endif()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/predictor_readme_example.cpp CONTENT "${CMAKE_MATCH_1}")
add_executable(predictor_readme_example ${CMAKE_CURRENT_BINARY_DIR}/predictor_readme_example.cpp)
target_link_libraries(predictor_readme_example PRIVATE crowdsight::predictor crowdsight_warnings)
add_test(NAME predictor_readme_example COMMAND predictor_readme_example)
set_tests_properties(predictor_readme_example PROPERTIES LABELS predictor)
# Packaging: install the predictor component, then configure + build + run tests/consumer against it.
add_test(NAME predictor_install_consumer
         COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX=${CMAKE_CXX_COMPILER} "-DEXTRA_FLAGS=$<$<BOOL:${CROWDSIGHT_SANITIZE}>:-fsanitize=address,undefined>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(predictor_install_consumer PROPERTIES LABELS predictor TIMEOUT 300)


crowdsight_test(predictor_v2_precision_test SOURCES predictor_v2_precision_test.cpp LIBS crowdsight::predictor
                LABELS predictor)
crowdsight_test(predictor_v2_shadow_test SOURCES predictor_v2_shadow_test.cpp LIBS crowdsight::predictor
                LABELS predictor)
crowdsight_test(predictor_v2_fusion_test SOURCES predictor_v2_fusion_test.cpp LIBS crowdsight::predictor
                LABELS predictor)
crowdsight_test(predictor_v2_output_test SOURCES predictor_v2_output_test.cpp LIBS crowdsight::predictor
                LABELS predictor)
crowdsight_test(predictor_v2_supporter_test SOURCES predictor_v2_supporter_test.cpp LIBS crowdsight::predictor
                LABELS predictor)
crowdsight_test(predictor_v2_recently_seen_test SOURCES predictor_v2_recently_seen_test.cpp LIBS crowdsight::predictor
                LABELS predictor)
crowdsight_test(predictor_robustness_test SOURCES predictor_robustness_test.cpp LIBS crowdsight::predictor
                LABELS reliability)

if(NOT CROWDSIGHT_PREDICTOR_ONLY)
  crowdsight_test(scenario_loader_test SOURCES scenario_loader_test.cpp LIBS crowdsight::sim LABELS sim)
  crowdsight_test(scenario_override_test SOURCES scenario_override_test.cpp LIBS crowdsight::sim LABELS sim)
  crowdsight_test(sim_world_test SOURCES sim_world_test.cpp LIBS crowdsight::sim LABELS sim)
  crowdsight_test(sim_authored_random_test SOURCES sim_authored_random_test.cpp LIBS crowdsight::sim LABELS sim)
  crowdsight_test(sim_walkers_test SOURCES sim_walkers_test.cpp LIBS crowdsight::sim LABELS sim)
  target_include_directories(sim_walkers_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)  # the models' headers
  crowdsight_test(sim_lidar_test SOURCES sim_lidar_test.cpp LIBS crowdsight::sim LABELS sim)
  crowdsight_test(sim_robot_test SOURCES sim_robot_test.cpp LIBS crowdsight::sim LABELS sim)
  crowdsight_test(sim_run_cli_test SOURCES sim_run_cli_test.cpp LIBS crowdsight::sim LABELS sim)
  crowdsight_test(sim_atomic_file_test SOURCES sim_atomic_file_test.cpp LIBS crowdsight::sim LABELS reliability)
  crowdsight_test(nav_planner_test SOURCES nav_planner_test.cpp LIBS crowdsight::nav LABELS eval)
  crowdsight_test(nav_metrics_test SOURCES nav_metrics_test.cpp LIBS crowdsight_eval_score LABELS eval)
  crowdsight_test(nav_closed_loop_test SOURCES nav_closed_loop_test.cpp LIBS crowdsight_eval_score LABELS eval)
  if(TARGET crowdsight-diag-nav)  # the contact diagnostic's end-to-end test
    target_compile_definitions(nav_closed_loop_test PRIVATE CROWDSIGHT_DIAG_NAV="$<TARGET_FILE:crowdsight-diag-nav>")
    add_dependencies(nav_closed_loop_test crowdsight-diag-nav)
  endif()
  if(TARGET crowdsight-diag-geometry)  # the estimate-geometry diagnostic's end-to-end test
    crowdsight_test(diag_geometry_test SOURCES diag_geometry_test.cpp LABELS eval)
    target_compile_definitions(diag_geometry_test PRIVATE
                               CROWDSIGHT_DIAG_GEOMETRY="$<TARGET_FILE:crowdsight-diag-geometry>")
    add_dependencies(diag_geometry_test crowdsight-diag-geometry)
  endif()
  if(TARGET crowdsight-diag-ceiling)  # the ceiling-decomposition diagnostic's end-to-end test
    crowdsight_test(diag_ceiling_test SOURCES diag_ceiling_test.cpp LABELS eval)
    target_compile_definitions(diag_ceiling_test PRIVATE CROWDSIGHT_DIAG_CEILING="$<TARGET_FILE:crowdsight-diag-ceiling>")
    add_dependencies(diag_ceiling_test crowdsight-diag-ceiling)
  endif()
  if(TARGET crowdsight-diag-combine)  # the combination-bound diagnostic's end-to-end test
    crowdsight_test(diag_combine_test SOURCES diag_combine_test.cpp LABELS eval)
    target_compile_definitions(diag_combine_test PRIVATE CROWDSIGHT_DIAG_COMBINE="$<TARGET_FILE:crowdsight-diag-combine>")
    add_dependencies(diag_combine_test crowdsight-diag-combine)
  endif()
  crowdsight_test(eval_classify_test SOURCES eval_classify_test.cpp LIBS crowdsight_eval_score LABELS eval)
  crowdsight_test(eval_metrics_test SOURCES eval_metrics_test.cpp LIBS crowdsight_eval_score LABELS eval)
  crowdsight_test(eval_experiment_test SOURCES eval_experiment_test.cpp LIBS crowdsight_eval_score LABELS eval)
  crowdsight_test(eval_hashing_test SOURCES eval_hashing_test.cpp LIBS crowdsight_eval_score LABELS eval)
  crowdsight_test(eval_occupancy_test SOURCES eval_occupancy_test.cpp LIBS crowdsight_eval_score LABELS eval)
  crowdsight_test(eval_own_evidence_test SOURCES eval_own_evidence_test.cpp LIBS crowdsight_eval_score
                  LABELS eval)
  crowdsight_test(eval_reaction_oracle_test SOURCES eval_reaction_oracle_test.cpp LIBS crowdsight_eval_score
                  LABELS eval)
  crowdsight_test(eval_batch_test SOURCES eval_batch_test.cpp LIBS crowdsight_eval_score nlohmann_json::nlohmann_json
                  LABELS eval)
  crowdsight_test(eval_regression_test SOURCES eval_regression_test.cpp LIBS nlohmann_json::nlohmann_json
                  LABELS eval)
  crowdsight_test(eval_motion_stats_test SOURCES eval_motion_stats_test.cpp LIBS crowdsight_eval_score LABELS eval)
  crowdsight_test(walkers_cli_test SOURCES walkers_cli_test.cpp LABELS eval)
  crowdsight_test(suite_models_cli_test SOURCES suite_models_cli_test.cpp LIBS nlohmann_json::nlohmann_json
                  LABELS eval)
  crowdsight_test(bad_scenarios_test SOURCES bad_scenarios_test.cpp LABELS reliability)
  crowdsight_test(predictor_paper_preset_test SOURCES predictor_paper_preset_test.cpp LIBS crowdsight_eval_score
                  crowdsight::sim crowdsight::predictor LABELS predictor)
  crowdsight_test(predictor_equivariance_test SOURCES predictor_equivariance_test.cpp LIBS crowdsight::sim
                  crowdsight::predictor LABELS predictor)
  crowdsight_test(cli_usability_test SOURCES cli_usability_test.cpp LABELS reliability)
  # Packaging: `cmake --install --component crowdsight_cli` gives a working bin/crowdsight.
  add_test(NAME cli_install
           COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_cli
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/paper.yaml
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_cli/run_install_cli.cmake)
  set_tests_properties(cli_install PROPERTIES LABELS reliability TIMEOUT 120)
  # The READMEs' marked result numbers (tools/readme_numbers) against a fresh 80-seed batch.
  find_program(CROWDSIGHT_PYTHON3 python3)
  if(CROWDSIGHT_PYTHON3 AND NOT CROWDSIGHT_SANITIZE)  # an 80-seed batch: too slow under ASan
    add_test(NAME readme_numbers
             COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:crowdsight> -DPYTHON=${CROWDSIGHT_PYTHON3}
                     -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/readme_numbers
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_numbers/run_readme_numbers.cmake)
    set_tests_properties(readme_numbers PROPERTIES LABELS eval TIMEOUT 600)
    # tools/rotate_scenario.py (README, "The same scenes turned"); skips without PyYAML.
    add_test(NAME rotate_scenario
             COMMAND ${CROWDSIGHT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/rotate_scenario/check_rotate_scenario.py
                     ${PROJECT_SOURCE_DIR} $<TARGET_FILE:crowdsight> ${CMAKE_CURRENT_BINARY_DIR}/rotate_scenario)
    set_tests_properties(rotate_scenario PROPERTIES LABELS reliability TIMEOUT 60 SKIP_RETURN_CODE 77)
    # tools/scale_walker_speed.py (the same scenes with slower or faster walkers); skips without PyYAML.
    add_test(NAME scale_walker_speed
             COMMAND ${CROWDSIGHT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scale_walker_speed/check_scale_walker_speed.py
                     ${PROJECT_SOURCE_DIR} $<TARGET_FILE:crowdsight> ${CMAKE_CURRENT_BINARY_DIR}/scale_walker_speed)
    set_tests_properties(scale_walker_speed PROPERTIES LABELS reliability TIMEOUT 60 SKIP_RETURN_CODE 77)
  else()
    message(STATUS "python3 not found: ctest readme_numbers is not registered (tools/dev installs python3)")
  endif()
  crowdsight_test(bounded_memory_test SOURCES bounded_memory_test.cpp LIBS crowdsight_eval_score crowdsight::sim crowdsight::predictor
                  LABELS reliability)
  crowdsight_test(dataset_test SOURCES dataset_test.cpp LIBS crowdsight::eval crowdsight::sim ${OpenCV_LIBS} LABELS sim)
  crowdsight_test(offline_logs_test SOURCES offline_logs_test.cpp LIBS crowdsight::eval crowdsight::sim LABELS eval)
  crowdsight_test(replay_test SOURCES replay_test.cpp LIBS crowdsight_eval_score crowdsight::sim crowdsight::predictor ${OpenCV_LIBS} LABELS sim)
  crowdsight_test(replay_datasets_test SOURCES replay_datasets_test.cpp
                  LIBS crowdsight::eval crowdsight::sim ${OpenCV_LIBS} LABELS sim)
  crowdsight_test(report_render_test SOURCES report_render_test.cpp
                  LIBS crowdsight_eval_render crowdsight::sim ${OpenCV_LIBS} LABELS report)
  crowdsight_test(report_plots_test SOURCES report_plots_test.cpp
                  LIBS crowdsight_eval_render ${OpenCV_LIBS} LABELS report)
  # report.html in headless chromium (skips when chromium is absent; CI installs it separately).
  crowdsight_test(report_browser_test SOURCES report_browser_test.cpp LIBS ${OpenCV_LIBS} LABELS report)
endif()

if(CROWDSIGHT_FUZZ)
  add_subdirectory(fuzz)  # libFuzzer targets, see tools/fuzz
endif()
crowdsight_test(predictor_v2_mean_ray_test SOURCES predictor_v2_mean_ray_test.cpp LIBS crowdsight::predictor
                LABELS predictor)

# Formatting: every C++ source matches the committed .clang-format. Pinned to clang-format 14 (Debian 12's):
# other versions format some constructs differently, so they skip rather than fail. To fix a failure:
#   clang-format -i $(git ls-files '*.cpp' '*.hpp' '*.h')
find_program(CROWDSIGHT_CLANG_FORMAT NAMES clang-format-14 clang-format)
set(_format_version "")
if(CROWDSIGHT_CLANG_FORMAT)
  execute_process(COMMAND ${CROWDSIGHT_CLANG_FORMAT} --version OUTPUT_VARIABLE _format_version ERROR_QUIET)
endif()
if(_format_version MATCHES "version 14\\.")
  file(GLOB_RECURSE _format_sources CONFIGURE_DEPENDS
       LIST_DIRECTORIES false RELATIVE ${PROJECT_SOURCE_DIR}
       ${PROJECT_SOURCE_DIR}/sim/*.cpp ${PROJECT_SOURCE_DIR}/sim/*.hpp
       ${PROJECT_SOURCE_DIR}/predictor/*.cpp ${PROJECT_SOURCE_DIR}/predictor/*.hpp
       ${PROJECT_SOURCE_DIR}/eval/*.cpp ${PROJECT_SOURCE_DIR}/eval/*.hpp
       ${PROJECT_SOURCE_DIR}/tools/*.cpp ${PROJECT_SOURCE_DIR}/tools/*.hpp
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp ${PROJECT_SOURCE_DIR}/tests/*.h)
  add_test(NAME format_clang_format
           COMMAND ${CROWDSIGHT_CLANG_FORMAT} --dry-run --Werror ${_format_sources}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
  add_test(NAME format_clang_format
           COMMAND sh -c "echo 'clang-format 14 not found (${CROWDSIGHT_CLANG_FORMAT}): formatting not checked'; exit 77")
  set_tests_properties(format_clang_format PROPERTIES SKIP_RETURN_CODE 77)
endif()
set_tests_properties(format_clang_format PROPERTIES LABELS reliability)
