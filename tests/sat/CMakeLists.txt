# One executable per component, mirroring include/hybrid/sat/.
foreach(component propagate analyze heap restart reduce dimacs assumptions search enumerate propagator)
  hybrid_add_test(sat_${component} ${component}.cpp)
endforeach()

if(TARGET hybrid-sat)
  hybrid_add_test(sat_tool tool.cpp)
  target_compile_definitions(sat_tool PRIVATE HYBRID_SAT_TOOL="$<TARGET_FILE:hybrid-sat>")
  add_dependencies(sat_tool hybrid-sat)
endif()
