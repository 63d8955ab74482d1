# The shipped instances and reference data equal, file for file, the material they
# were copied from, when that is present beside the repository (HYBRID_SHARED_DIR);
# without it the test is skipped.
add_test(NAME data_shared_copy
         COMMAND ${CMAKE_COMMAND} -DSHARED=${HYBRID_SHARED_DIR} -DEXAMPLES=${HYBRID_EXAMPLES_DIR}
                 -DREFERENCE=${HYBRID_REFERENCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_shared.cmake)
set_tests_properties(data_shared_copy PROPERTIES SKIP_REGULAR_EXPRESSION "data_shared_copy: skipped")
