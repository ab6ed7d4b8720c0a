# Runs one command and checks its exit status and output, for CLI tests:
#   cmake -DCOMMAND=<;-list> -DEXIT_CODE=<n> -DEXPECT=<regex> [-DREJECT=<regex>] -P expect.cmake
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT code STREQUAL EXIT_CODE)
  message(FATAL_ERROR "exit status ${code}, expected ${EXIT_CODE}\n--- output ---\n${all}")
endif()
if(DEFINED EXPECT AND NOT all MATCHES "${EXPECT}")
  message(FATAL_ERROR "output does not match '${EXPECT}'\n--- output ---\n${all}")
endif()
if(DEFINED REJECT AND all MATCHES "${REJECT}")
  message(FATAL_ERROR "output matches '${REJECT}'\n--- output ---\n${all}")
endif()
message(STATUS "ok (exit ${code})")
