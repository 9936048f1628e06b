# crowdsight::eval — ground truth scoring, batch experiments, reports (OpenCV rendering).
add_library(crowdsight_eval
  src/dataset_map.cpp
  src/offline_logs.cpp
  src/replay.cpp
)
add_library(crowdsight::eval ALIAS crowdsight_eval)
target_include_directories(crowdsight_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crowdsight_eval PUBLIC crowdsight::sim crowdsight::predictor
                      PRIVATE ${OpenCV_LIBS} TBB::tbb crowdsight_warnings)

# Episode rendering, plots and the HTML report (OpenCV). A library of its own so it builds and is
# tested without the scoring code; crowdsight::eval re-exports it.
add_library(crowdsight_eval_render STATIC
  src/render_draw.cpp
  src/render_frame.cpp
  src/render_video.cpp
  src/render_data.cpp
  src/plot.cpp
  src/plot_batch.cpp
  src/html_report.cpp
)
target_include_directories(crowdsight_eval_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crowdsight_eval_render PUBLIC crowdsight::sim crowdsight::predictor
                      PRIVATE ${OpenCV_LIBS} crowdsight_warnings)
target_link_libraries(crowdsight_eval PUBLIC crowdsight_eval_render)

# Ground-truth scoring, metrics, batch/merge and their outputs (eval/README.md). A library of its
# own so it builds and is tested without the renderer; crowdsight::eval re-exports it.
add_library(crowdsight_eval_score STATIC
  src/ground_truth.cpp
  src/classify.cpp
  src/metrics.cpp
  src/baseline.cpp
  src/hashing.cpp
  src/seed_evaluator.cpp
  src/summary.cpp
  src/table.cpp
  src/batch.cpp
)
target_include_directories(crowdsight_eval_score PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crowdsight_eval_score PUBLIC crowdsight::sim crowdsight::predictor
                      PRIVATE TBB::tbb crowdsight_warnings)
target_link_libraries(crowdsight_eval PUBLIC crowdsight_eval_score)
