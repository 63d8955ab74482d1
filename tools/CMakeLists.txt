# hybrid_add_tool(NAME source...) — a command-line tool built from the library.
function(hybrid_add_tool name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hybrid_dev hybrid::tools)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tools)
endfunction()

file(GLOB hybrid_tool_cmake ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${hybrid_tool_cmake})
  include(${f})
endforeach()
