# Ground-truth scoring, metrics, baselines, batch/merge, replay and their outputs (eval/README.md).
# No OpenCV: scoring builds and is tested without the renderer.

# The experiment file (experiment.hpp: a scenario with its predictor:, costmap: and eval: sections) is
# its own small library: it needs only the simulator's loader and the settings structs, so what reads
# experiment files without scoring them (tests/fuzz/fuzz_scenario_loader) does not build the scorer.
add_library(crowdsight_eval_experiment STATIC src/experiment.cpp)
add_library(crowdsight::eval_experiment ALIAS crowdsight_eval_experiment)
target_include_directories(crowdsight_eval_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crowdsight_eval_experiment PUBLIC crowdsight::sim crowdsight::predictor
                      PRIVATE crowdsight_warnings)

add_library(crowdsight_eval_score STATIC
  src/ground_truth.cpp
  src/classify.cpp
  src/shadow.cpp
  src/occupancy.cpp
  src/bootstrap.cpp
  src/benchmark.cpp
  src/suite.cpp
  src/metrics.cpp
  src/baseline.cpp
  src/reaction_oracle.cpp
  src/hashing.cpp
  src/seed_evaluator.cpp
  src/summary.cpp
  src/table.cpp
  src/batch.cpp
  src/replay.cpp
  src/replay_poses.cpp
  src/offline_logs.cpp
  src/navigation.cpp
  src/nav_metrics.cpp
  src/motion_stats.cpp
  src/motion_report.cpp
)
add_library(crowdsight::eval_score ALIAS crowdsight_eval_score)
target_include_directories(crowdsight_eval_score PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crowdsight_eval_score PUBLIC crowdsight::eval_experiment crowdsight::sim crowdsight::predictor crowdsight::nav
                      PRIVATE TBB::tbb nlohmann_json::nlohmann_json OpenSSL::Crypto crowdsight_warnings)
