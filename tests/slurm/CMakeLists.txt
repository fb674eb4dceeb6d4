# A study sharded onto a real single-node Slurm cluster (tools/slurm/study.sbatch) gives the
# tables of a single-process run. It starts munged, slurmctld and slurmd on this machine
# (Debian's munge and slurm-wlm, from tools/setup.sh) and runs the 40-trial study twice on the
# 2 CPUs: serial, so that no other test competes for them. Label slurm_no_sanitize: the
# sanitizer run (--label-exclude no_sanitize, a regex) leaves it out, since the sanitizers would
# only see the mmsim study code that the cli tests already run. `ctest -L slurm` runs it alone.
add_test(NAME slurm.study_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_array_test.sh $<TARGET_FILE:mmsim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.study_array PROPERTIES LABELS "slurm;slurm_no_sanitize" TIMEOUT 600
                                                 RUN_SERIAL TRUE)
