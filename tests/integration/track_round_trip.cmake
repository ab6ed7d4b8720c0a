# `infosched simulate --tracks`, then `infosched track` on its measurements:
# the replayed tracks.csv equals the closed-loop one byte for byte, and its
# associations.csv accounts for every measurement (check_associations.py).
#   cmake -DINFOSCHED=<program> -DCONFIG=<yaml> -DPOLICY=<name> -DOUT=<dir> -P track_round_trip.cmake
execute_process(COMMAND ${INFOSCHED} simulate ${CONFIG} --policy ${POLICY} --runs 3 --tracks --no-plot --out ${OUT}/closed_loop
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "simulate failed (${code}):\n${out}${err}")
endif()
execute_process(COMMAND ${INFOSCHED} track ${CONFIG} --measurements ${OUT}/closed_loop/measurements.csv --out ${OUT}/replay
                        --associations
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "track failed (${code}):\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/closed_loop/tracks.csv ${OUT}/replay/tracks.csv
                RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "the replayed tracks differ from the closed-loop ones")
endif()
execute_process(COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/check_associations.py
                        ${OUT}/closed_loop/measurements.csv ${OUT}/replay
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "associations.csv does not account for the log (${code}):\n${out}${err}")
endif()
message(STATUS "replay reproduces the closed loop; ${out}")
