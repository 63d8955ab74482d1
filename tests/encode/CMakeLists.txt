hybrid_add_test(encode_cardinality cardinality.cpp)
hybrid_add_test(encode_encoder encoder.cpp)
set_tests_properties(encode_encoder PROPERTIES ENVIRONMENT "HYBRID_MINISAT=minisat")
