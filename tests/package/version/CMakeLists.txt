# Configure-only project for the package-version tests (run_version_request.cmake): asks
# find_package for orient at ORIENT_REQUEST (EXACT if ORIENT_EXACT) from the installed prefix.
cmake_minimum_required(VERSION 3.20)
project(orient_version_request LANGUAGES NONE)

set(ORIENT_REQUEST "" CACHE STRING "the version to ask find_package for")
option(ORIENT_EXACT "ask for exactly that version" OFF)
set(exact "")
if(ORIENT_EXACT)
  set(exact EXACT)
endif()
find_package(orient ${ORIENT_REQUEST} ${exact} CONFIG REQUIRED)
message(STATUS "orient-version-request: found ${orient_VERSION}")
