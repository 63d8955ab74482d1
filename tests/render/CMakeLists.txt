# The plan viewer: its drawing and files (render), and the page in headless
# Chromium (browser.sh; skipped when Chromium is missing).
hybrid_add_test(render render.cpp)
target_include_directories(render PRIVATE ${PROJECT_SOURCE_DIR}/tools)

# The browser test draws the page with hybrid-plan --render, as a user does.
if(TARGET hybrid-plan)
  foreach(domain_name legged/ll-02 manipulation/rm-02)
    get_filename_component(name ${domain_name} NAME)
    get_filename_component(domain ${domain_name} DIRECTORY)
    add_test(NAME render.browser.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser.sh $<TARGET_FILE:hybrid-plan>
                     ${HYBRID_EXAMPLES_DIR}/${domain}/instances/${name}.json ${CMAKE_CURRENT_BINARY_DIR}/browser
                     ${CMAKE_CURRENT_BINARY_DIR}/browser/${name}.png 3)
    set_tests_properties(render.browser.${name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()
