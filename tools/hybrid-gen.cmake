# hybrid-gen: random instances of both domains (tools/hybrid-gen/).
hybrid_add_tool(hybrid-gen hybrid-gen/main.cpp)
target_link_libraries(hybrid-gen PRIVATE hybrid_legged_planners hybrid_manipulation_planners)
hybrid_front_end(hybrid-gen/main.cpp)
