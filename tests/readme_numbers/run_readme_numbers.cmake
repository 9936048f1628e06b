# ctest driver: a fresh 80-seed batch of scenarios/paper.yaml (what `tools/dev reproduce` runs), then
# `tools/readme_numbers --check` on the READMEs: fails when a marked <!-- numbers:NAME --> block
# disagrees with the run (the diff is printed). Fix with: tools/readme_numbers <batch dir>.
foreach(v CLI PYTHON SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_readme_numbers.cmake: -D${v}= is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CLI} batch scenarios/paper.yaml --seeds 80 --no-progress --out ${WORK_DIR}
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "batch failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${PYTHON} ${SOURCE_DIR}/tools/readme_numbers --check ${WORK_DIR}
                        ${SOURCE_DIR}/README.md ${SOURCE_DIR}/eval/README.md
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "README numbers disagree with a fresh batch (rc ${rc}); run "
                      "tools/readme_numbers ${WORK_DIR} and commit:\n${err}")
endif()
