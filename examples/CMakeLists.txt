# pathctl examples: the demo and the comparison tools.
function(pathctl_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pathctl::pathctl pathctl_warnings pathctl_sanitize)
endfunction()

pathctl_add_example(pathctl_demo demo.cpp)

if(PATHCTL_BUILD_TESTS)
  add_test(NAME demo_smoke COMMAND pathctl_demo ${CMAKE_CURRENT_BINARY_DIR}/demo-smoke)
  set_tests_properties(demo_smoke PROPERTIES FIXTURES_REQUIRED demo_dir)
  add_test(NAME demo_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/demo-smoke)
  set_tests_properties(demo_dir PROPERTIES FIXTURES_SETUP demo_dir)
endif()

pathctl_add_example(pathctl_compare compare.cpp)

pathctl_add_example(pathctl_tune_skid tune_skid.cpp)

pathctl_add_example(pathctl_chapter3 chapter3.cpp)
