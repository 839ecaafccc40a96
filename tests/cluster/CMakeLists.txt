# Sweeps sharded as a Slurm array (scripts/sweep-array.sbatch, unchanged):
# on a single-node Slurm cluster the test starts (SKIP, exit 77, when its
# daemons cannot run here), and the same array under GNU parallel, which
# must run wherever the suite does. Both need the Debian packages of
# scripts/install-deps.sh test (slurmctld, slurmd, slurm-client, munge,
# parallel). docs/sweeps-on-clusters.md says what they check.
set(MM_CLUSTER_TESTS ${CMAKE_CURRENT_SOURCE_DIR})
set(MM_SWEEP_ARRAY ${CMAKE_SOURCE_DIR}/scripts/sweep-array.sbatch)
add_test(NAME cluster.slurm_array
         COMMAND ${MM_CLUSTER_TESTS}/slurm_array_test.sh $<TARGET_FILE:mmsim-headless> ${MM_SWEEP_ARRAY})
add_test(NAME cluster.parallel_array
         COMMAND ${MM_CLUSTER_TESTS}/parallel_array_test.sh $<TARGET_FILE:mmsim-headless> ${MM_SWEEP_ARRAY})
set_tests_properties(cluster.slurm_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
set_tests_properties(cluster.parallel_array PROPERTIES TIMEOUT 180)
# The docs show the script in full; they must show it as it is.
add_test(NAME cluster.docs_script COMMAND ${MM_CLUSTER_TESTS}/docs_script_test.sh ${CMAKE_SOURCE_DIR})
