# Named variants of paper A at 2 realisations, one policy: each variant runs
# in the folder of its name with its changes made together (and "as_is" with
# none), sweep.csv names the variant on each row, and --policy keeps one
# policy per point.
file(REMOVE_RECURSE ${DIR})
include(${CMAKE_CURRENT_LIST_DIR}/sweep_checks.cmake)
# Not through run_sweep: a function's arguments would split the variant at its ';'.
execute_process(COMMAND ${INFOSCHED} sweep ${CONFIG} --variant "as_is:"
                        --variant "small:tracker.max_hypotheses=10;policies[S2].reward.params.alpha=0.3"
                        --policy S2 --out ${DIR} --runs 2 --no-plot
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "sweep: exit ${code}\n${out}\n${err}")
endif()
check_sweep_table(${DIR}/sweep.csv 3 "^point,variant,policy,realisations," "^small,small,S2,2,")
file(READ ${DIR}/small/config.yaml small)
if(NOT small MATCHES "alpha: 0\\.3" OR NOT small MATCHES "max_hypotheses: 10")
  message(FATAL_ERROR "the variant's config does not hold both its changes")
endif()
file(READ ${DIR}/as_is/config.yaml as_is)
if(as_is MATCHES "max_hypotheses: 10\n")
  message(FATAL_ERROR "the unchanged variant holds another's change")
endif()
message(STATUS "ok")
