# hybrid-gen: random instances of both domains (tools/hybrid-gen/).
hybrid_add_tool(hybrid-gen hybrid-gen/main.cpp)
