# hybrid_add_tool(NAME source...) — a command-line tool built from the library.
function(hybrid_add_tool name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hybrid_dev hybrid::tools)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tools)
endfunction()

# hybrid_front_end(SOURCE...) — units with no search of their own: they parse
# options, read and write files, and dispatch to engines that come compiled from
# examples/<domain>/planners.cpp. -O1 halves their build (hybrid-bench/main.cpp:
# 18.7 s of CPU against 34.6 s at -O3; hybrid-plan/legged.cpp 12.9 s against 17.3 s).
function(hybrid_front_end)
  set_source_files_properties(${ARGN} DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)
endfunction()

file(GLOB hybrid_tool_cmake ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${hybrid_tool_cmake})
  include(${f})
endforeach()
