hybrid_add_test(examples_legged_checks legged_checks.cpp)
hybrid_add_test(examples_legged_load legged_load.cpp)
hybrid_add_test(examples_manipulation_checks manipulation_checks.cpp)
hybrid_add_test(examples_manipulation_load manipulation_load.cpp)
hybrid_add_test(examples_tutorial tutorial.cpp)
# The plan tests: the default entry skips the cases tagged [.slow]; a second
# entry, labelled slow, runs them.
foreach(domain legged manipulation)
  hybrid_add_test(examples_${domain}_plans ${domain}_plans.cpp)
  add_test(NAME examples_${domain}_plans_slow COMMAND examples_${domain}_plans "[slow]")
  set_tests_properties(examples_${domain}_plans_slow PROPERTIES LABELS slow)
endforeach()
