# The benchmark on a one-node Slurm cluster started by the test (sweep.sh); it
# skips, with the reason, where slurm-wlm and munge are not installed or cannot run.
# The timeout is above the sum of the script's own waits, so that its trap, not a kill
# by ctest, stops the daemons.
if(TARGET hybrid-bench)
  add_test(NAME slurm_sweep
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh $<TARGET_FILE:hybrid-bench> ${HYBRID_REFERENCE_DIR}/tiny)
  set_tests_properties(slurm_sweep PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
