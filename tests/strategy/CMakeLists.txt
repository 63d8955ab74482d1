hybrid_add_tests(strategy combinations.cpp engine.cpp empty_steps.cpp diagnose.cpp composition.cpp
  explanations.cpp pre.cpp result_table.cpp)
# They plan on the tutorial's fetch domain with its compiled engines.
hybrid_compiled_engines(strategy_tests tutorial)
hybrid_test_target(empty_steps strategy_empty_steps)
hybrid_compiled_engines(${empty_steps} tutorial)
hybrid_add_slow_test(strategy_combinations)
