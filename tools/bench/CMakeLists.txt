# crowdsight-bench: Google Benchmark figures quoted in the README.
find_package(benchmark REQUIRED)
add_executable(crowdsight-bench
  bench_sim.cpp
  bench_predictor.cpp
  bench_nav.cpp
)
target_link_libraries(crowdsight-bench PRIVATE crowdsight::sim crowdsight::predictor crowdsight::nav crowdsight_eval_score
                      benchmark::benchmark_main
                      crowdsight_warnings)
