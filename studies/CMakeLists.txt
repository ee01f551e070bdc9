# The study workflow (studies/README.md) in the default tier, label `study`: the small study
# through Snakemake against `demkit run` of the same cases, killed and restarted, through the
# Slurm profile with a fake sbatch, the paper study's dry run, and the data file's case files.
# Snakemake is installed by ./kit (Debian package snakemake); without it on PATH the tests that
# need it are skipped (exit 77), which ./kit test reports as NOT CHECKED.
set(study_test ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_study.py)
set(study_work ${CMAKE_CURRENT_BINARY_DIR}/tests)
foreach(t small killed slurm dry-run data)
  set(cmd /usr/bin/python3 ${study_test} ${t} $<TARGET_FILE:demkit> ${study_work}/${t})
  if(t STREQUAL "killed")
    list(APPEND cmd ${study_work}/small)
  endif()
  add_test(NAME study:${t} COMMAND ${cmd})
  set_tests_properties(study:${t} PROPERTIES LABELS study TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(study:small PROPERTIES FIXTURES_SETUP study_small PROCESSORS 2)
set_tests_properties(study:killed PROPERTIES FIXTURES_REQUIRED study_small PROCESSORS 2)
# the report's verdicts on hand-worked tables, and reports/paper.md written from the committed
# tables (no Snakemake needed)
add_test(NAME study:report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_report.py)
set_tests_properties(study:report PROPERTIES LABELS study TIMEOUT 120)
