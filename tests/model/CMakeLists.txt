hybrid_add_tests(model ground.cpp lower.cpp simulate.cpp validate.cpp explore.cpp reachability.cpp)
