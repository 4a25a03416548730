# Unit tests: every tests/*.cpp is one GoogleTest executable, each test case one ctest test.
# The high-precision reference (tests/reference/) uses boost::multiprecision (header-only).
find_package(GTest REQUIRED)
# Boost, glm::glm and Eigen3::Eigen come from cmake/peer_libraries.cmake.
include(GoogleTest)

add_library(orient_test_support INTERFACE)
target_include_directories(orient_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orient_test_support INTERFACE orient::orient orient_warnings Boost::headers
                      GTest::gtest GTest::gtest_main)

file(GLOB ORIENT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS ORIENT_TEST_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE orient_test_support)
  # GLM and Eigen are test-only dependencies, for cross-checks.
  target_link_libraries(${name} PRIVATE glm::glm Eigen3::Eigen)
  # batch_scalar_elements_test runs batch_test's suite (batch_test_body.hpp) on the other element
  # path: a prefix keeps its ctest names distinct from batch_test's.
  set(prefix "")
  if(name STREQUAL "batch_scalar_elements_test")
    set(prefix "scalar_elements.")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${prefix}")
endforeach()

# Every public header compiles on its own, in C++17 and in C++20, with the project's warnings.
file(GLOB ORIENT_PUBLIC_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/orient/*.hpp)
foreach(std 17 20)
  set(sources)
  foreach(header IN LISTS ORIENT_PUBLIC_HEADERS)
    get_filename_component(stem ${header} NAME_WE)
    set(tu ${CMAKE_CURRENT_BINARY_DIR}/headers/cxx${std}/${stem}.cpp)
    # The second include checks the include guard (so clang-tidy's duplicate-include is expected).
    file(CONFIGURE OUTPUT ${tu} CONTENT "#include <orient/${stem}.hpp>\n#include <orient/${stem}.hpp>  // NOLINT(readability-duplicate-include)\n")
    list(APPEND sources ${tu})
  endforeach()
  add_library(orient_headers_cxx${std} OBJECT ${sources})
  target_link_libraries(orient_headers_cxx${std} PRIVATE orient::orient orient_warnings glm::glm Eigen3::Eigen)
  set_target_properties(orient_headers_cxx${std} PROPERTIES CXX_STANDARD ${std} CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
endforeach()

add_subdirectory(package)
