# crowdsight::eval — two libraries in two folders, so that scoring links no OpenCV:
#   eval/score/   crowdsight::eval_score  — ground truth, classes, metrics, baselines, batch/merge,
#                                           replay and offline logs, summary.json and table.md
#                 (the experiment-file loader inside it is crowdsight::eval_experiment, see there)
#   eval/render/  crowdsight::eval_render — frames, video, plots and the HTML report (OpenCV)
# crowdsight::eval re-exports both for the CLI.
add_subdirectory(nav)     # crowdsight::nav — the local planner of the closed-loop benchmark (Eigen + predictor types)
add_subdirectory(score)
add_subdirectory(render)

add_library(crowdsight_eval INTERFACE)
add_library(crowdsight::eval ALIAS crowdsight_eval)
target_link_libraries(crowdsight_eval INTERFACE crowdsight_eval_score crowdsight_eval_render)
