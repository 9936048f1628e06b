include(GoogleTest)

# crowdsight_test(NAME SOURCES a.cpp b.cpp LIBS lib...)
function(crowdsight_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock crowdsight_warnings)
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

if(NOT CROWDSIGHT_PREDICTOR_ONLY)
  crowdsight_test(scenario_loader_test SOURCES scenario_loader_test.cpp LIBS crowdsight::sim LABELS sim)
  crowdsight_test(eval_classify_test SOURCES eval_classify_test.cpp LIBS crowdsight_eval_score LABELS eval)
  crowdsight_test(eval_metrics_test SOURCES eval_metrics_test.cpp LIBS crowdsight_eval_score LABELS eval)
  crowdsight_test(eval_hashing_test SOURCES eval_hashing_test.cpp LIBS crowdsight_eval_score LABELS eval)
  crowdsight_test(bad_scenarios_test SOURCES bad_scenarios_test.cpp LABELS reliability)
  crowdsight_test(report_render_test SOURCES report_render_test.cpp
                  LIBS crowdsight_eval_render crowdsight::sim ${OpenCV_LIBS} LABELS report)
endif()

if(CROWDSIGHT_FUZZ)
  add_subdirectory(fuzz)  # libFuzzer targets, see tools/fuzz
endif()
