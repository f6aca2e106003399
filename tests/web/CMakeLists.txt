# The web page in a real browser (issue 19, docs/web.md): headless Chromium (Debian's chromium and
# chromium-driver) driven by python3-selenium against a real fsdynd. Label integration, about 15 s.
if(NOT TARGET fsdynd)
  return()
endif()
find_program(FSDYN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME web.browser
         COMMAND ${FSDYN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web_test.py $<TARGET_FILE:fsdynd>
                 ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(web.browser PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 180)
add_test(NAME web.bundle_up_to_date COMMAND ${FSDYN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bundle_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(web.bundle_up_to_date PROPERTIES LABELS unit)
