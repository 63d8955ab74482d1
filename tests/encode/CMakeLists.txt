hybrid_add_tests(encode cardinality.cpp encoder.cpp goal_terms.cpp)
set_tests_properties(encode_encoder PROPERTIES ENVIRONMENT "HYBRID_MINISAT=minisat")
