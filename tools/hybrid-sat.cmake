hybrid_add_tool(hybrid-sat hybrid-sat.cpp)
