# Every C++ snippet of the documentation builds and runs: the ```cpp blocks of
# each page of docs/ and of README.md form one program (extract_snippets.cmake),
# run from the source tree so that "examples/legged/instances/..." finds the
# shipped instances, as the README's commands do. Editing a page re-runs CMake.
# The pages' programs build as one unit, each in a namespace of its own, since they
# include the same headers (six units took 98 CPU-s); docs.PAGE runs `docs_pages PAGE`.
include(${CMAKE_CURRENT_SOURCE_DIR}/extract_snippets.cmake)

file(GLOB hybrid_doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
list(APPEND hybrid_doc_pages ${PROJECT_SOURCE_DIR}/README.md)
set(includes "")
set(programs "")
set(dispatch "")
foreach(page ${hybrid_doc_pages})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${page})
  get_filename_component(name ${page} NAME_WE)
  hybrid_extract_snippets(${page} docs_${name} page_includes code found)
  if(NOT found)
    continue()
  endif()
  string(APPEND includes "${page_includes}")
  string(APPEND programs "${code}")
  string(APPEND dispatch "    if (page == \"${name}\") return docs_${name}::main();\n")
  add_test(NAME docs.${name} COMMAND docs_pages ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
set(unit "// Generated from the pages of docs/ and README.md by tests/docs/CMakeLists.txt; edit the pages, not this file.\n")
string(APPEND unit "${includes}#include <cstdio>\n#include <string_view>\n\n${programs}\n")
string(APPEND unit "int main(int argc, char** argv) {\n    const std::string_view page = argc == 2 ? argv[1] : \"\";\n")
string(APPEND unit "${dispatch}    std::fprintf(stderr, \"usage: docs_pages PAGE (a page of docs/ or README)\\n\");\n    return 2;\n}\n")
set(source ${CMAKE_CURRENT_BINARY_DIR}/snippets/pages.cpp)
set(old "")
if(EXISTS ${source})
  file(READ ${source} old)
endif()
if(NOT old STREQUAL unit)  # rewritten only when a page changes, so an unchanged page costs no rebuild
  file(WRITE ${source} "${unit}")
endif()
add_executable(docs_pages ${source})
target_link_libraries(docs_pages PRIVATE hybrid_dev hybrid::tools)
target_include_directories(docs_pages PRIVATE ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tools)
# The pages that plan on an example domain run the engines compiled with its planners.
foreach(domain legged manipulation tutorial)
  if(includes MATCHES "#include \"${domain}/")
    hybrid_compiled_engines(docs_pages ${domain})
  endif()
endforeach()

# Quoted code (`// fragment of PATH` blocks) stays equal to its source file.
add_test(NAME docs.fragments COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_fragments.cmake)
