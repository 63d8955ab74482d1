hybrid_add_tests(portfolio race.cpp)
# They plan on the tutorial's fetch domain with its compiled engines.
hybrid_compiled_engines(portfolio_tests tutorial)
