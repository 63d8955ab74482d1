hybrid_add_tests(strategy combinations.cpp engine.cpp empty_steps.cpp diagnose.cpp composition.cpp
  explanations.cpp result_table.cpp)
hybrid_add_slow_test(strategy_combinations)
