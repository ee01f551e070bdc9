# Mutation self-test (label `mutation`, also `full` so that the default tier -LE 'full|bench'
# never runs it): every seeded fault of catalogue.json applied to a scratch copy of HEAD,
# rebuilt and run against `ctest -L 'unit|single|assembly|hard'`; writes reports/mutation.md.
# CPU-heavy (about 2 min per mutant on 2 cores): run it niced, e.g.
#   nice ./kit ctest -L mutation --output-on-failure
add_test(NAME mutation:self-test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_mutation.py --source ${PROJECT_SOURCE_DIR}
                 --report ${PROJECT_SOURCE_DIR}/reports/mutation.md)
set_tests_properties(mutation:self-test PROPERTIES LABELS "mutation;full" TIMEOUT 14400)
# Default tier: every catalogue entry still names a line of the tree exactly once, so a refactor
# of reference/ cannot quietly turn mutants into "no match".
add_test(NAME unit:mutation-catalogue-current
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_mutation.py --source ${PROJECT_SOURCE_DIR} --check-catalogue)
set_tests_properties(unit:mutation-catalogue-current PROPERTIES LABELS "unit")
