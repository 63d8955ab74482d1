# Code generation dominates the build of every test unit, so the tests build at -O1
# (a planner unit: 9 s of CPU, against 13.5 s at -O2 and 19.8 s at -O3). The searches
# they run most come optimised from the planner libraries (examples/CMakeLists.txt and
# hybrid_toy_planners below); the few tests that run searches of their own at length
# are in hybrid_optimised_tests.
string(REPLACE "-O3" "-O1" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
set(hybrid_optimised_tests search_states reliability_planning_differential_legged
    reliability_planning_differential_manipulation strategy_empty_steps)

# One Catch2 main, compiled once and linked into every test executable.
find_package(Catch2 2.13 REQUIRED)
add_library(hybrid_catch_main OBJECT catch_main.cpp)
target_link_libraries(hybrid_catch_main PUBLIC Catch2::Catch2)
# The toy domain's planners, compiled once for every test that dispatches on it.
add_library(hybrid_toy_planners STATIC support/toy_planners.cpp)
target_link_libraries(hybrid_toy_planners PRIVATE hybrid_dev)
target_compile_options(hybrid_toy_planners PRIVATE $<$<CONFIG:Release>:-O2>)

# hybrid_add_test(NAME source...) — one executable, one ctest entry.
function(hybrid_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hybrid_dev hybrid_catch_main nlohmann_json::nlohmann_json
    hybrid_legged_planners hybrid_manipulation_planners hybrid_toy_planners)
  target_compile_definitions(${name} PRIVATE
    HYBRID_EXAMPLES_DIR="${HYBRID_EXAMPLES_DIR}"
    HYBRID_REFERENCE_DIR="${HYBRID_REFERENCE_DIR}"
    HYBRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HYBRID_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  if(name IN_LIST hybrid_optimised_tests)
    target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O2>)
  endif()
endfunction()

file(GLOB hybrid_test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${hybrid_test_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
