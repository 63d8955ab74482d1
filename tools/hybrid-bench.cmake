# hybrid-bench: one translation unit per domain, each instantiating only the
# configurations it benchmarks, around the engines that examples/<domain>/planners.cpp
# compiles once.
hybrid_add_tool(hybrid-bench
  hybrid-bench/main.cpp
  hybrid-bench/legged.cpp
  hybrid-bench/manipulation.cpp)
target_link_libraries(hybrid-bench PRIVATE hybrid_legged_planners hybrid_manipulation_planners)
hybrid_front_end(hybrid-bench/main.cpp hybrid-bench/legged.cpp hybrid-bench/manipulation.cpp)
