# Each example domain's planners (every composition, hybrid::make_planner),
# compiled once for the tools and the tests that choose a planner at run time;
# the tutorial's fetch domain's for the tests and snippets that plan on it.
foreach(domain legged manipulation tutorial)
  add_library(hybrid_${domain}_planners STATIC ${domain}/planners.cpp)
  target_link_libraries(hybrid_${domain}_planners PRIVATE hybrid_dev PUBLIC hybrid::hybrid)
  target_include_directories(hybrid_${domain}_planners PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
# The benchmark domains' planners build at -O2: the same searches as at -O3 took the same
# time (hybrid-plan, 12 benchmark runs three times each, both builds in turn: 0.99× in
# geometric mean) and build in about 47 CPU-s each instead of 56-59.
target_compile_options(hybrid_legged_planners PRIVATE $<$<CONFIG:Release>:-O2>)
target_compile_options(hybrid_manipulation_planners PRIVATE $<$<CONFIG:Release>:-O2>)
# The tutorial's fetch domain only plans small problems (the tutorial, the tests and the
# snippets): its planners build at -O1 (24 CPU-s, against 35 at -O3).
target_compile_options(hybrid_tutorial_planners PRIVATE $<$<CONFIG:Release>:-O1>)

# hybrid_compiled_engines(TARGET DOMAIN...) — TARGET takes the engines of each DOMAIN
# from hybrid_DOMAIN_planners instead of instantiating them in each of its units (the
# viewer's test unit: 32.5 CPU-s with its own, 24.8 without): DOMAIN/planners.hpp, their
# extern declarations, is included ahead of each unit (-include). The sources stay as a
# user writes them: the documentation's snippets, the fuzz targets that libFuzzer builds.
function(hybrid_compiled_engines target)
  foreach(domain ${ARGN})
    target_link_libraries(${target} PRIVATE hybrid_${domain}_planners)
    target_compile_options(${target} PRIVATE "SHELL:-include ${domain}/planners.hpp")
  endforeach()
endfunction()

file(GLOB hybrid_example_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${hybrid_example_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
