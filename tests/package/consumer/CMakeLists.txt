# A separate project that uses orient the three ways a user can: find_package after install,
# add_subdirectory of a source tree, and FetchContent. Built with the strictest warnings.
cmake_minimum_required(VERSION 3.20)
project(orient_consumer LANGUAGES CXX)

set(ORIENT_MODE "find_package" CACHE STRING "find_package | add_subdirectory | fetchcontent")
set(ORIENT_SOURCE_DIR "" CACHE PATH "orient's source tree (add_subdirectory, fetchcontent)")

if(ORIENT_MODE STREQUAL "find_package")
  find_package(orient CONFIG REQUIRED)  # which versions it accepts: tests/package/version
elseif(ORIENT_MODE STREQUAL "add_subdirectory")
  add_subdirectory(${ORIENT_SOURCE_DIR} orient)
elseif(ORIENT_MODE STREQUAL "fetchcontent")
  include(FetchContent)
  # A local git repository stands in for the project's public one (no network here or in CI).
  FetchContent_Declare(orient GIT_REPOSITORY ${ORIENT_SOURCE_DIR} GIT_TAG HEAD)
  FetchContent_MakeAvailable(orient)
else()
  message(FATAL_ERROR "unknown ORIENT_MODE '${ORIENT_MODE}'")
endif()

# orient's own tests must not leak into a consumer's build.
if(TARGET orient_warnings OR TARGET smoke_test)
  message(FATAL_ERROR "orient built its own tests or helper targets inside a consumer project")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE orient::orient)
# The version CMake knows (the package version file for find_package, orient's project() otherwise)
# must be the headers' ORIENT_VERSION_STRING: main.cpp static_asserts it.
if(ORIENT_MODE STREQUAL "find_package")
  set(cmake_version ${orient_VERSION})
elseif(ORIENT_MODE STREQUAL "add_subdirectory")
  get_directory_property(cmake_version DIRECTORY ${ORIENT_SOURCE_DIR} DEFINITION orient_VERSION)
else()
  get_directory_property(cmake_version DIRECTORY ${orient_SOURCE_DIR} DEFINITION orient_VERSION)
endif()
if(NOT cmake_version MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+$")
  message(FATAL_ERROR "no orient version known to CMake ('${cmake_version}', ${ORIENT_MODE})")
endif()
message(STATUS "orient ${cmake_version} (${ORIENT_MODE})")
target_compile_definitions(consumer PRIVATE ORIENT_EXPECTED_VERSION="${cmake_version}")
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
