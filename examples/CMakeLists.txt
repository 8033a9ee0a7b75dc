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
pathctl_add_example(pathctl_person_follow person_follow.cpp)
pathctl_add_example(pathctl_chapter5 chapter5.cpp)

if(PATHCTL_BUILD_TESTS)
  # The chapter-5 experiment and the person-following system must finish
  # without a collision (their exit status says so).
  add_test(NAME chapter5_smoke COMMAND pathctl_chapter5 ${CMAKE_CURRENT_BINARY_DIR}/demo-smoke)
  add_test(NAME person_follow_smoke COMMAND pathctl_person_follow ${CMAKE_CURRENT_BINARY_DIR}/demo-smoke)
  set_tests_properties(chapter5_smoke person_follow_smoke PROPERTIES FIXTURES_REQUIRED demo_dir)
endif()
