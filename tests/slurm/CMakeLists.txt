# The Slurm end-to-end test (tests/slurm/slurm_test.sh): a real single-node cluster, skipped
# (exit 77) without root, Slurm and munge. Only in unsanitised builds: it tests the job array
# plumbing, which the sanitiser builds would only repeat.
if(NOT SCOUT_SANITIZE AND NOT SCOUT_TSAN)
  add_test(NAME slurm_end_to_end
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:scout>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_end_to_end PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                       LABELS slurm RUN_SERIAL TRUE)
endif()
