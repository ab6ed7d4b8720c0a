# --resume reuses the records of the same build and refuses those of a run
# whose plugin library has changed since, though the plugin's declared
# version is the same: a copy of the test plugins' library, run, resumed,
# then changed by one byte appended and resumed again.
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR}/plugins)
configure_file(${TESTLIB} ${DIR}/plugins/test_plugins.so COPYONLY)
set(run ${CMAKE_COMMAND} -E env INFOSCHED_PLUGIN_PATH=${DIR}/plugins ${INFOSCHED} run ${CONFIG} --out ${DIR}/run
    --runs 2 --no-plot)
execute_process(COMMAND ${run} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "run: exit ${code}\n${out}\n${err}")
endif()
execute_process(COMMAND ${run} --resume RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "resume with the same library: exit ${code}\n${out}\n${err}")
endif()
file(APPEND ${DIR}/plugins/test_plugins.so "changed")
execute_process(COMMAND ${run} --resume RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0)
  message(FATAL_ERROR "resume after the plugin library changed reused its records\n${out}\n${err}")
endif()
if(NOT err MATCHES "belongs to another run")
  message(FATAL_ERROR "resume after the plugin library changed: not the stale-record error\n${out}\n${err}")
endif()
