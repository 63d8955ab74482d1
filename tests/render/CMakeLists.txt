# The plan viewer: its drawing and files (render), and the page in headless
# Chromium (browser.sh; skipped when Chromium is missing).
hybrid_add_test(render render.cpp)
target_include_directories(render PRIVATE ${PROJECT_SOURCE_DIR}/tools)

add_executable(render_make_page make_page.cpp)
target_link_libraries(render_make_page PRIVATE hybrid_dev nlohmann_json::nlohmann_json hybrid_legged_planners
  hybrid_manipulation_planners)
target_include_directories(render_make_page PRIVATE ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tools)

foreach(domain_name legged/ll-02 manipulation/rm-02)
  get_filename_component(name ${domain_name} NAME)
  get_filename_component(domain ${domain_name} DIRECTORY)
  add_test(NAME render.browser.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser.sh $<TARGET_FILE:render_make_page>
                   ${HYBRID_EXAMPLES_DIR}/${domain}/instances/${name}.json ${CMAKE_CURRENT_BINARY_DIR}/browser
                   ${CMAKE_CURRENT_BINARY_DIR}/browser/${name}.png 3)
  set_tests_properties(render.browser.${name} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
