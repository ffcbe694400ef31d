# rbcvr view (docs/view.md): the page's data without a browser (test_view), and
# the page itself in Debian's chromium (view_browser, tests/view/run_view_test.sh).
# Both carry the label view: ctest -L view.
add_executable(test_view ${CMAKE_CURRENT_SOURCE_DIR}/test_view.cpp)
target_link_libraries(test_view PRIVATE rbcvr_test_support rbcvr_view GTest::gtest_main)
rbcvr_warnings(test_view)
add_dependencies(test_view rbcvr)
gtest_discover_tests(test_view DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS view)

# A missing chromium, node or web/node_modules fails (setup installs them);
# RBCVR_VIEW_TEST=0 in the environment skips it (exit 77).
add_test(NAME view_browser
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_view_test.sh $<TARGET_FILE:rbcvr> ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/view_test)
set_tests_properties(view_browser PROPERTIES LABELS view SKIP_RETURN_CODE 77 TIMEOUT 600)
