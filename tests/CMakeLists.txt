# One Catch2 main, compiled once and linked into every test executable.
find_package(Catch2 2.13 REQUIRED)
add_library(hybrid_catch_main OBJECT catch_main.cpp)
target_link_libraries(hybrid_catch_main PUBLIC Catch2::Catch2)

# hybrid_add_test(NAME source...) — one executable, one ctest entry.
function(hybrid_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hybrid_dev hybrid_catch_main nlohmann_json::nlohmann_json)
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
