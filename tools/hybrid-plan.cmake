# hybrid-plan: one translation unit per domain; each domain's planners (8^checks
# instantiations) come compiled from examples/<domain>/planners.cpp.
hybrid_add_tool(hybrid-plan
  hybrid-plan/main.cpp
  hybrid-plan/legged.cpp
  hybrid-plan/manipulation.cpp)
target_link_libraries(hybrid-plan PRIVATE hybrid_legged_planners hybrid_manipulation_planners)
hybrid_front_end(hybrid-plan/main.cpp hybrid-plan/legged.cpp hybrid-plan/manipulation.cpp)
