# Console examples (each one also runs as a ctest test), and the GLFW gimbal-lock demo when its
# dependencies are present.
add_executable(quickstart quickstart.cpp)
target_link_libraries(quickstart PRIVATE orient::orient orient_warnings)
if(ORIENT_BUILD_TESTS)
  add_test(NAME example.quickstart COMMAND quickstart)
  set_tests_properties(example.quickstart PROPERTIES
    PASS_REGULAR_EXPRESSION "rotate\\(q, x\\) = \\(0.000, 1.000, 0.000\\).*maps z to \\(0.000, 0.000, -1.000\\).*reflection")
endif()
