# hybrid_add_tool(NAME source...) — a command-line tool built from the library.
function(hybrid_add_tool name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hybrid_dev hybrid::tools)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tools)
endfunction()

# hybrid_front_end(SOURCE...) — units that parse options, read and write files and
# dispatch to the domains' units, with no search of their own: -O1 halves their
# build (hybrid-bench/main.cpp: 18.7 s of CPU against 34.6 s at -O3).
function(hybrid_front_end)
  set_source_files_properties(${ARGN} DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)
endfunction()

file(GLOB hybrid_tool_cmake ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${hybrid_tool_cmake})
  include(${f})
endforeach()
