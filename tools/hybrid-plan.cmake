# hybrid-plan: one translation unit per domain, so that each domain's planners
# (8^checks instantiations) compile in parallel.
hybrid_add_tool(hybrid-plan
  hybrid-plan/main.cpp
  hybrid-plan/legged.cpp
  hybrid-plan/manipulation.cpp)
