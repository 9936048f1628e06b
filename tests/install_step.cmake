# Shared by the ctest drivers that test an install of the build tree (consumer/run_consumer.cmake,
# install_cli/run_install_cli.cmake), included with include(): the required -D variables, run() and the
# install step.

# FATAL_ERROR unless every variable named is defined (-DNAME=... on the cmake -P command line).
function(require_defined)
  get_filename_component(script ${CMAKE_SCRIPT_MODE_FILE} NAME)
  foreach(v ${ARGN})
    if(NOT DEFINED ${v})
      message(FATAL_ERROR "${script}: -D${v}= is required")
    endif()
  endforeach()
endfunction()

# Run a command; FATAL_ERROR with its output unless it exits 0. Its stdout is printed and left in
# last_out.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
  set(last_out "${out}" PARENT_SCOPE)
endfunction()

# Empty WORK_DIR, then cmake --install the component of BINARY_DIR into WORK_DIR/prefix.
function(install_component component)
  file(REMOVE_RECURSE ${WORK_DIR})
  run(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${WORK_DIR}/prefix --component ${component})
endfunction()
