# Each example domain's planners (every composition, hybrid::make_planner),
# compiled once for the tools and the tests that choose a planner at run time.
foreach(domain legged manipulation)
  add_library(hybrid_${domain}_planners STATIC ${domain}/planners.cpp)
  target_link_libraries(hybrid_${domain}_planners PRIVATE hybrid_dev PUBLIC hybrid::hybrid)
  target_include_directories(hybrid_${domain}_planners PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

file(GLOB hybrid_example_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${hybrid_example_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
