hybrid_add_test(strategy_combinations combinations.cpp)
add_test(NAME strategy_combinations_slow COMMAND strategy_combinations "[slow]")
set_tests_properties(strategy_combinations_slow PROPERTIES LABELS slow)
hybrid_add_test(strategy_engine engine.cpp)
