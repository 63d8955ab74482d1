hybrid_add_test(portfolio_race race.cpp)
