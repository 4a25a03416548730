# orient_reference: the 113-bit reference arithmetic (tests/reference/mp.cpp, over
# boost::multiprecision) compiled once for the tests and the accuracy-table tool.
# - Always IEEE (-fno-fast-math): a -ffast-math build of the tests measures against the same
#   reference as the default build.
# - Always optimised and never instrumented: the reference is the tests' yardstick, not code under
#   test, and most of a sanitizer build's test time was spent in instrumented -O1 multiprecision
#   arithmetic. The tests that call it are still built and run with the build's sanitizers.
add_library(orient_reference STATIC ${PROJECT_SOURCE_DIR}/tests/reference/mp.cpp)
target_include_directories(orient_reference PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(orient_reference PUBLIC orient::orient PRIVATE orient_warnings Boost::headers)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(orient_reference PRIVATE -fno-fast-math -O2)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # clang warns that -fno-fast-math overrides -ffast-math's -ffp-contract=fast: that is the point.
    target_compile_options(orient_reference PRIVATE -Wno-overriding-t-option)
  endif()
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
    target_compile_options(orient_reference PRIVATE -fno-sanitize=all)
  endif()
endif()
