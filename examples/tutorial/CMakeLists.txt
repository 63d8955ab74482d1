add_executable(tutorial main.cpp)
target_link_libraries(tutorial PRIVATE hybrid_dev)
hybrid_compiled_engines(tutorial tutorial)
target_compile_options(tutorial PRIVATE $<$<CONFIG:Release>:-O1>) # as its planners
if(HYBRID_BUILD_TESTS)
  add_test(NAME example.tutorial COMMAND tutorial)
endif()
