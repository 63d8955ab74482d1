# Reliability: differential tests of the solver and the planners, limits, faults in
# user checks, and every error message (docs/reliability.md lists what each covers).
hybrid_add_test(reliability_solver_differential solver_differential.cpp)
hybrid_add_test(reliability_planning_differential_legged planning_differential_legged.cpp)
hybrid_add_test(reliability_planning_differential_manipulation planning_differential_manipulation.cpp)
# Pre on the balance check precomputes a million inputs per spec that gives it Pre.
set_tests_properties(reliability_planning_differential_legged PROPERTIES LABELS slow)
hybrid_add_test(reliability_check_faults check_faults.cpp)
hybrid_add_test(reliability_inconsistent_check_debug inconsistent_check_debug.cpp)
if(TARGET hybrid-plan)
  hybrid_add_test(reliability_cli_limits cli_limits.cpp)
  target_compile_definitions(reliability_cli_limits PRIVATE HYBRID_PLAN_TOOL="$<TARGET_FILE:hybrid-plan>")
  add_dependencies(reliability_cli_limits hybrid-plan)
  set_tests_properties(reliability_cli_limits PROPERTIES LABELS slow)  # real time limits, seconds each
endif()
hybrid_add_test(reliability_error_messages error_messages.cpp)
hybrid_add_test(reliability_random_problems random_problems.cpp)
add_test(NAME reliability_random_problems_slow COMMAND reliability_random_problems "[slow]")
set_tests_properties(reliability_random_problems_slow PROPERTIES LABELS slow)
