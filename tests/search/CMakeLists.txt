# The state-space search against the SAT search, the reference counts and BFS.
# The default entry skips the cases tagged [.slow]; a second entry, labelled slow, runs them.
hybrid_add_test(search_states states.cpp)
add_test(NAME search_states_slow COMMAND search_states "[slow]")
set_tests_properties(search_states_slow PROPERTIES LABELS slow)
