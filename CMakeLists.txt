cmake_minimum_required(VERSION 3.20)

# The version has one source of truth, include/orient/version.hpp (docs/release.md): its macros are
# read here, before project(), so the package version file, orient.pc and the packages agree with
# what the headers say.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/orient/version.hpp orient_version_lines
     REGEX "^#define ORIENT_VERSION_(MAJOR|MINOR|PATCH|STRING) ")
foreach(part MAJOR MINOR PATCH)
  if(NOT orient_version_lines MATCHES "#define ORIENT_VERSION_${part} ([0-9]+)")
    message(FATAL_ERROR "include/orient/version.hpp: no ORIENT_VERSION_${part}")
  endif()
  set(orient_version_${part} ${CMAKE_MATCH_1})
endforeach()
set(orient_version_from_header ${orient_version_MAJOR}.${orient_version_MINOR}.${orient_version_PATCH})
if(NOT orient_version_lines MATCHES "#define ORIENT_VERSION_STRING \"([^\"]*)\"" OR
   NOT CMAKE_MATCH_1 STREQUAL orient_version_from_header)
  message(FATAL_ERROR "include/orient/version.hpp: ORIENT_VERSION_STRING \"${CMAKE_MATCH_1}\" is not "
                      "ORIENT_VERSION_MAJOR.MINOR.PATCH (${orient_version_from_header})")
endif()

project(orient VERSION ${orient_version_from_header} LANGUAGES CXX
        DESCRIPTION "Header-only C++17 rotation math: quaternions, Euler angles, matrices, interpolation")

# Tests, examples and benchmarks are built by default only when orient is the top-level project, so
# that add_subdirectory() and FetchContent consumers get just the library target.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(ORIENT_IS_TOP_LEVEL ON)
else()
  set(ORIENT_IS_TOP_LEVEL OFF)
endif()
option(ORIENT_BUILD_TESTS "Build orient's unit tests" ${ORIENT_IS_TOP_LEVEL})
option(ORIENT_BUILD_EXAMPLES "Build orient's examples" ${ORIENT_IS_TOP_LEVEL})
option(ORIENT_BUILD_BENCHMARKS "Build orient's benchmarks" ${ORIENT_IS_TOP_LEVEL})
option(ORIENT_BUILD_TOOLS "Build orient's tools (accuracy table generator)" ${ORIENT_IS_TOP_LEVEL})
option(ORIENT_BUILD_FUZZERS "Build orient's libFuzzer targets (needs clang++; see fuzz/README.md)" OFF)

include(GNUInstallDirs)

add_library(orient INTERFACE)
add_library(orient::orient ALIAS orient)
target_compile_features(orient INTERFACE cxx_std_17)
target_include_directories(orient INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# Warnings are errors in the project's own targets (never imposed on consumers of the library
# target, and not even defined when orient is a subproject).
if(ORIENT_BUILD_TESTS OR ORIENT_BUILD_EXAMPLES OR ORIENT_BUILD_BENCHMARKS OR ORIENT_BUILD_TOOLS OR ORIENT_BUILD_FUZZERS)
  add_library(orient_warnings INTERFACE)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(orient_warnings INTERFACE
      -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Werror)
  endif()
endif()

include(cmake/install.cmake)
if(ORIENT_IS_TOP_LEVEL)
  include(cmake/docs.cmake)
  include(cmake/packaging.cmake)
endif()

if(ORIENT_BUILD_TESTS OR ORIENT_BUILD_BENCHMARKS OR ORIENT_BUILD_TOOLS)
  include(cmake/peer_libraries.cmake)
endif()
if(ORIENT_BUILD_TESTS OR ORIENT_BUILD_TOOLS)
  include(cmake/reference.cmake)
endif()

if(ORIENT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ORIENT_BUILD_EXAMPLES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
if(ORIENT_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(ORIENT_BUILD_TOOLS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
if(ORIENT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
