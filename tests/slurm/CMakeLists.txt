# scripts/slurm/experiment.sbatch on a real single-node Slurm cluster (scripts/slurm/local-cluster.sh).
foreach(pair "array:ArrayTasksAndMergeEqualALocalRun" "resume:KilledTasksAreRedoneByResubmitting")
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 case)
  list(GET pair 1 behaviour)
  set(name SlurmSweep.${behaviour})
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:zumotwin>
                   ${ZUMOTWIN_SOURCE_ROOT} ${case})
  # Each case brings up a 2-CPU cluster of its own; two at once would share the 2 cores.
  set_tests_properties(${name} PROPERTIES LABELS "slurm" SKIP_RETURN_CODE 77 TIMEOUT 600
                                          RESOURCE_LOCK slurm_cluster)
endforeach()
