# One test file per component, mirroring include/hybrid/sat/.
set(sat_tests propagate.cpp analyze.cpp heap.cpp restart.cpp reduce.cpp dimacs.cpp assumptions.cpp
  search.cpp enumerate.cpp propagator.cpp decision_groups.cpp)
if(TARGET hybrid-sat)
  list(APPEND sat_tests tool.cpp)
endif()
hybrid_add_tests(sat ${sat_tests})
if(TARGET hybrid-sat)
  hybrid_test_target(tool sat_tool)
  target_compile_definitions(${tool} PRIVATE HYBRID_SAT_TOOL="$<TARGET_FILE:hybrid-sat>")
  add_dependencies(${tool} hybrid-sat)
endif()
