hybrid_add_tests(encode cardinality.cpp encoder.cpp)
set_tests_properties(encode_encoder PROPERTIES ENVIRONMENT "HYBRID_MINISAT=minisat")
