# Reliability: differential tests of the solver and the planners, limits, faults in
# user checks, and every error message (docs/reliability.md lists what each covers).
set(reliability_tests solver_differential.cpp planning_differential_legged.cpp
  planning_differential_manipulation.cpp check_faults.cpp error_messages.cpp random_problems.cpp)
if(TARGET hybrid-plan)
  list(APPEND reliability_tests cli_limits.cpp)
endif()
hybrid_add_tests(reliability ${reliability_tests})
# A debug-compiled unit (#undef NDEBUG before any include): in an executable with the
# others, the linker could keep their NDEBUG copies of the templates it tests.
hybrid_add_test(reliability_inconsistent_check_debug inconsistent_check_debug.cpp)
# Pre on the balance check precomputes a million inputs per spec that gives it Pre.
set_tests_properties(reliability_planning_differential_legged PROPERTIES LABELS slow)
if(TARGET hybrid-plan)
  hybrid_test_target(cli_limits reliability_cli_limits)
  target_compile_definitions(${cli_limits} PRIVATE HYBRID_PLAN_TOOL="$<TARGET_FILE:hybrid-plan>")
  add_dependencies(${cli_limits} hybrid-plan)
  set_tests_properties(reliability_cli_limits PROPERTIES LABELS slow)  # real time limits, seconds each
endif()
hybrid_add_slow_test(reliability_random_problems)
