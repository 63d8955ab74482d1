# Every C++ snippet of the documentation builds and runs: the ```cpp blocks of
# each page of docs/ and of README.md form one program (extract_snippets.cmake),
# run from the source tree so that "examples/legged/instances/..." finds the
# shipped instances, as the README's commands do. Editing a page re-runs CMake.
include(${CMAKE_CURRENT_SOURCE_DIR}/extract_snippets.cmake)

file(GLOB hybrid_doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
list(APPEND hybrid_doc_pages ${PROJECT_SOURCE_DIR}/README.md)
foreach(page ${hybrid_doc_pages})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${page})
  get_filename_component(name ${page} NAME_WE)
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/snippets/${name}.cpp)
  hybrid_extract_snippets(${page} ${unit} found)
  if(NOT found)
    continue()
  endif()
  add_executable(docs_${name} ${unit})
  target_link_libraries(docs_${name} PRIVATE hybrid_dev hybrid::tools)
  target_include_directories(docs_${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tools)
  # A page that plans on an example domain runs the engines compiled with its planners.
  file(READ ${unit} code)
  foreach(domain legged manipulation tutorial)
    if(code MATCHES "#include \"${domain}/")
      hybrid_compiled_engines(docs_${name} ${domain})
    endif()
  endforeach()
  add_test(NAME docs.${name} COMMAND docs_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# Quoted code (`// fragment of PATH` blocks) stays equal to its source file.
add_test(NAME docs.fragments COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_fragments.cmake)
