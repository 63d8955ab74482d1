hybrid_add_tests(model lower.cpp simulate.cpp validate.cpp explore.cpp)
