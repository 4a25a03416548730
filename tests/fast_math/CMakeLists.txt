# fast_math_test: orient built twice into one program, once with the project's floating-point flags
# and once with -O2 -ffast-math, each result checked against the 113-bit reference
# (tests/fast_math_test.cpp says what is covered).
#
# tests/CMakeLists.txt already makes tests/fast_math_test.cpp a test executable of its own (its
# glob over tests/*.cpp: the GoogleTest driver, registered with gtest_discover_tests there). This
# file adds the two function tables to that target: the same source compiled once more per
# configuration, with ORIENT_FAST_MATH_TEST_PART naming the namespace its table is defined in.
# tests/CMakeLists.txt adds it after the glob's loop.
# GCC and clang only (the flag spelling); elsewhere the driver compiles to one skipped test. Nothing
# to do either when ORIENT_TESTS left fast_math_test out.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" OR NOT TARGET fast_math_test)
  return()
endif()
# The comparison needs an IEEE side: in a configuration whose own flags already are fast-math (the
# fastmath presets) the driver stays unlinked and skips.
if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${CMAKE_BUILD_TYPE}}" MATCHES "fast-math|-Ofast")
  return()
endif()
set(fast_math_source ${CMAKE_CURRENT_LIST_DIR}/../fast_math_test.cpp)

add_library(orient_fast_math_ieee OBJECT ${fast_math_source})
target_link_libraries(orient_fast_math_ieee PRIVATE orient_test_support)
target_compile_definitions(orient_fast_math_ieee PRIVATE ORIENT_FAST_MATH_TEST_PART=ieee)

add_library(orient_fast_math_fast OBJECT ${fast_math_source})
target_link_libraries(orient_fast_math_fast PRIVATE orient_test_support)
target_compile_definitions(orient_fast_math_fast PRIVATE ORIENT_FAST_MATH_TEST_PART=fast)
# After the configuration's own flags, so these win (-O2 also in Debug builds; -ffast-math implies
# -ffinite-math-only and -fassociative-math, which the ISA namespace's name records).
target_compile_options(orient_fast_math_fast PRIVATE -O2 -ffast-math)

target_link_libraries(fast_math_test PRIVATE orient_fast_math_ieee orient_fast_math_fast Boost::headers)
target_compile_definitions(fast_math_test PRIVATE ORIENT_FAST_MATH_TEST_LINKED)
