# records/ (the floor of app/ and reports/): Stats at n = 0, 1, 2, the aggregation of rho1*
# over converged, not-converged and diverged runs, the trial record, the hasher and the field readers
# in-process, and the dirty-build refusal and relative paths of issue #34 (records_tests); the run's table and the bundle's Fig. 9 from the same records
# (records_agreement_tests: app/ and reports/, gnuplot at run time).
add_executable(records_tests test_stats.cpp test_learn_aggregate.cpp test_hash_fields.cpp test_trial_record.cpp test_same_run.cpp
                             test_provenance.cpp)
target_link_libraries(records_tests PRIVATE amos_records amos_gtest_main)
gtest_discover_tests(records_tests TEST_PREFIX "records." DISCOVERY_TIMEOUT 30)

if(TARGET amos_experiments AND TARGET amos_reports)
  add_executable(records_agreement_tests test_agreement.cpp)
  target_link_libraries(records_agreement_tests PRIVATE amos_experiments amos_reports amos_gtest_main)
  target_compile_definitions(records_agreement_tests PRIVATE AMOS_DATA_DIR="${AMOS_DATA_DIR}")
  gtest_discover_tests(records_agreement_tests TEST_PREFIX "records." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)
endif()
