# The tests build at -O2: at -O3 the code generation of a planner takes a
# third longer, for no speed the tests need.
string(REPLACE "-O3" "-O2" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")

# One Catch2 main, compiled once and linked into every test executable.
find_package(Catch2 2.13 REQUIRED)
add_library(hybrid_catch_main OBJECT catch_main.cpp)
set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS -O1)  # Catch's runner: 20 s at -O3
target_link_libraries(hybrid_catch_main PUBLIC Catch2::Catch2)
# The toy domain's planners, compiled once for every test that dispatches on it.
add_library(hybrid_toy_planners STATIC support/toy_planners.cpp)
target_link_libraries(hybrid_toy_planners PRIVATE hybrid_dev)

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
endfunction()

file(GLOB hybrid_test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${hybrid_test_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
