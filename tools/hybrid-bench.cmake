# hybrid-bench: one translation unit per domain, each instantiating only the
# configurations it benchmarks.
hybrid_add_tool(hybrid-bench
  hybrid-bench/main.cpp
  hybrid-bench/legged.cpp
  hybrid-bench/manipulation.cpp)
hybrid_front_end(hybrid-bench/main.cpp)
