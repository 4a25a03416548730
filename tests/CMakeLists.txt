# Unit tests: every tests/*.cpp is one GoogleTest executable, each test case one ctest test.
# The high-precision reference (tests/reference/) is the orient_reference library (cmake/reference.cmake).
find_package(GTest REQUIRED)
# Boost, glm::glm and Eigen3::Eigen come from cmake/peer_libraries.cmake.
include(GoogleTest)

add_library(orient_test_support INTERFACE)
target_include_directories(orient_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orient_test_support INTERFACE orient::orient orient_warnings orient_reference Boost::headers
                      GTest::gtest GTest::gmock GTest::gtest_main)

file(GLOB ORIENT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# ORIENT_TESTS: a list of test names (tests/<name>.cpp) to build instead of all of them (the
# fastmath presets build the accuracy and robustness suites only).
set(ORIENT_TESTS "" CACHE STRING "Build only these tests (names of tests/*.cpp, ;-separated); empty: all")
if(ORIENT_TESTS)
  set(selected)
  foreach(name IN LISTS ORIENT_TESTS)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
      message(FATAL_ERROR "ORIENT_TESTS: no tests/${name}.cpp")
    endif()
    list(APPEND selected ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  endforeach()
  set(ORIENT_TEST_SOURCES ${selected})
endif()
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

# The fast-math differential test (IEEE and -ffast-math translation units in one program).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fast_math/CMakeLists.txt)
  add_subdirectory(fast_math)
endif()

if(NOT ORIENT_TESTS)
  # Every public header compiles on its own, in C++17 and in C++20, with the project's warnings.
  file(GLOB ORIENT_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include/orient
       ${PROJECT_SOURCE_DIR}/include/orient/*.hpp ${PROJECT_SOURCE_DIR}/include/orient/batch/*.hpp
       ${PROJECT_SOURCE_DIR}/include/orient/detail/*.hpp)
  foreach(std 17 20)
    set(sources)
    foreach(header IN LISTS ORIENT_PUBLIC_HEADERS)
      string(REPLACE "/" "_" stem ${header})
      string(REPLACE ".hpp" "" stem ${stem})
      set(tu ${CMAKE_CURRENT_BINARY_DIR}/headers/cxx${std}/${stem}.cpp)
      # The second include checks the include guard (so clang-tidy's duplicate-include is expected).
      file(CONFIGURE OUTPUT ${tu} CONTENT "#include <orient/${header}>\n#include <orient/${header}>  // NOLINT(readability-duplicate-include)\n")
      list(APPEND sources ${tu})
    endforeach()
    add_library(orient_headers_cxx${std} OBJECT ${sources})
    target_link_libraries(orient_headers_cxx${std} PRIVATE orient::orient orient_warnings glm::glm Eigen3::Eigen)
    set_target_properties(orient_headers_cxx${std} PROPERTIES CXX_STANDARD ${std} CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  endforeach()

  add_subdirectory(mixed_isa)
  add_subdirectory(package)
endif()
