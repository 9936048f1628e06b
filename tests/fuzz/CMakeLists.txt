# libFuzzer targets (issue 6). Configure with -DCROWDSIGHT_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ (see tools/fuzz).
# The sim, predictor and experiment-file libraries are instrumented for coverage (fuzzer-no-link) and ASan+UBSan, so
# every executable of this build tree links the sanitizer runtimes.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CROWDSIGHT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(CROWDSIGHT_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
foreach(lib crowdsight_sim crowdsight_predictor crowdsight_eval_experiment)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${CROWDSIGHT_FUZZ_SANITIZERS})
    target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
  endif()
endforeach()

function(crowdsight_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} crowdsight_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${CROWDSIGHT_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

crowdsight_fuzzer(fuzz_predictor_update crowdsight::predictor)
if(TARGET crowdsight_sim)
  crowdsight_fuzzer(fuzz_scenario_loader crowdsight::eval_experiment crowdsight::sim)
  crowdsight_fuzzer(fuzz_map_import crowdsight::sim)
endif()
