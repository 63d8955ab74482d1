hybrid_add_test(model_lower lower.cpp)
hybrid_add_test(model_simulate simulate.cpp)
hybrid_add_test(model_validate validate.cpp)
hybrid_add_test(model_explore explore.cpp)
