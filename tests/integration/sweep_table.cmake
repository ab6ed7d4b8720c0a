# A two-by-two sweep of paper A at 3 realisations: sweep.csv has a header and
# one row per point and policy (4 points x 4 policies), every point folder
# holds its config and summary, and the swept values appear in the table.
file(REMOVE_RECURSE ${DIR})
include(${CMAKE_CURRENT_LIST_DIR}/sweep_checks.cmake)
run_sweep(${CONFIG} --set "policies[S2].reward.params.alpha=0.3,0.7" --set "tracker.max_hypotheses=10,20"
          --out ${DIR} --runs 3 --no-plot)
check_sweep_table(${DIR}/sweep.csv 17
                  "^point,policies\\[S2\\]\\.reward\\.params\\.alpha,tracker\\.max_hypotheses,policy,realisations,rms_position_m"
                  "^3,0\\.7,20,random,3,")
foreach(p point_00 point_01 point_02 point_03)
  if(NOT EXISTS ${DIR}/${p}/config.yaml OR NOT EXISTS ${DIR}/${p}/summary.json)
    message(FATAL_ERROR "${p} lacks its config or summary")
  endif()
endforeach()
file(READ ${DIR}/point_02/config.yaml point)
if(NOT point MATCHES "alpha: 0\\.7" OR NOT point MATCHES "max_hypotheses: 10")
  message(FATAL_ERROR "point_02 does not hold its values")
endif()
message(STATUS "ok")
