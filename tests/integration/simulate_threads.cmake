# `infosched simulate` with 1 and 2 threads gives byte-identical files.
#   cmake -DINFOSCHED=<program> -DCONFIG=<yaml> -DOUT=<dir> -P simulate_threads.cmake
foreach(threads 1 2)
  execute_process(COMMAND ${INFOSCHED} simulate ${CONFIG} --out ${OUT}/threads${threads}
                          --runs 6 --threads ${threads} --policy random --no-plot
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "simulate --threads ${threads} failed (${code}):\n${out}${err}")
  endif()
endforeach()
foreach(file truth.csv platforms.csv measurements.csv)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/threads1/${file} ${OUT}/threads2/${file}
                  RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${file} differs between --threads 1 and --threads 2")
  endif()
endforeach()
message(STATUS "identical")
