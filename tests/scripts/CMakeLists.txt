# Tests of the project's scripts (bash), run by CTest like the C++ suites.
add_test(NAME CrossRunner.ProbesNativeOrQemu
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cross_runner_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/lib/cross-runner)
set_tests_properties(CrossRunner.ProbesNativeOrQemu PROPERTIES LABELS "unit;scripts")
add_test(NAME CheckLayers.FailsOnAPlantedUpwardDependency
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(CheckLayers.FailsOnAPlantedUpwardDependency PROPERTIES LABELS "unit;scripts")
if(TARGET nbvscout-bench-explore)
  add_test(NAME BenchExploreSweep.SummarisesEveryRunAndFailsOnAMissingReport
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_explore_sweep_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(BenchExploreSweep.SummarisesEveryRunAndFailsOnAMissingReport PROPERTIES LABELS "unit;scripts")
endif()
