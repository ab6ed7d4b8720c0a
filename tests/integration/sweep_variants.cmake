# Named variants of paper A at 2 realisations, one policy: each variant runs
# in the folder of its name with its changes made together (and "as_is" with
# none), sweep.csv names the variant on each row, and --policy keeps one
# policy per point.
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${INFOSCHED} sweep ${CONFIG} --variant "as_is:"
                        --variant "small:tracker.max_hypotheses=10;policies[S2].reward.params.alpha=0.3"
                        --policy S2 --out ${DIR} --runs 2 --no-plot
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "sweep: exit ${code}\n${out}\n${err}")
endif()
file(STRINGS ${DIR}/sweep.csv lines)
list(LENGTH lines n)
if(NOT n EQUAL 3)
  message(FATAL_ERROR "sweep.csv has ${n} lines, expected 3 (header, one policy of two variants)")
endif()
list(GET lines 0 header)
if(NOT header MATCHES "^point,variant,policy,realisations,")
  message(FATAL_ERROR "sweep.csv header: ${header}")
endif()
list(GET lines 2 last)
if(NOT last MATCHES "^small,small,S2,2,")
  message(FATAL_ERROR "sweep.csv last row: ${last}")
endif()
file(READ ${DIR}/small/config.yaml small)
if(NOT small MATCHES "alpha: 0\\.3" OR NOT small MATCHES "max_hypotheses: 10")
  message(FATAL_ERROR "the variant's config does not hold both its changes")
endif()
file(READ ${DIR}/as_is/config.yaml as_is)
if(as_is MATCHES "max_hypotheses: 10\n")
  message(FATAL_ERROR "the unchanged variant holds another's change")
endif()
message(STATUS "ok")
