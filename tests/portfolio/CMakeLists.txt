hybrid_add_tests(portfolio race.cpp)
