# The state-space search against the SAT search, the reference counts and BFS.
# The default entry skips the cases tagged [.slow]; a second entry, labelled slow, runs them.
hybrid_add_tests(search states.cpp)
hybrid_add_slow_test(search_states)
