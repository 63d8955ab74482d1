# `cmake --build BUILD --target docs`: the API reference (Doxygen) of the
# propagator hook and of the domain language, in BUILD/docs/html/index.html.
# The top-level CMakeLists.txt adds this folder only when Doxygen is found.
set(HYBRID_DOCS_OUTPUT ${CMAKE_CURRENT_BINARY_DIR})
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
add_custom_target(docs
  COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Doxygen: the API reference in ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
  VERBATIM)
