# Episode rendering, plots, dataset map images and the HTML report (OpenCV). Reads the scoring
# library's outputs; scoring never includes anything from here.
add_library(crowdsight_eval_render STATIC
  src/render_draw.cpp
  src/render_frame.cpp
  src/render_video.cpp
  src/render_data.cpp
  src/plot.cpp
  src/plot_batch.cpp
  src/html_report.cpp
  src/html_occlusion.cpp
  src/nav_report.cpp
  src/dataset_map.cpp
  src/costmap_preview.cpp
  src/motion_plots.cpp
)
add_library(crowdsight::eval_render ALIAS crowdsight_eval_render)
target_include_directories(crowdsight_eval_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crowdsight_eval_render PUBLIC crowdsight::sim crowdsight::predictor crowdsight_eval_score
                      PRIVATE ${OpenCV_LIBS} TBB::tbb nlohmann_json::nlohmann_json crowdsight_warnings)
