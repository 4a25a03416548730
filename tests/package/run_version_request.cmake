# cmake -P driver: configures tests/package/version, asking find_package for orient REQUEST
# (EXACT if EXACT is true), and checks the answer is EXPECT: "found" (and orient_VERSION is VERSION)
# or "rejected" (the configure fails because the installed version is not compatible, not for any
# other reason). Inputs: SOURCE_DIR (orient), BINARY_DIR (scratch), PREFIX, REQUEST, EXACT, EXPECT,
# VERSION.
file(REMOVE_RECURSE ${BINARY_DIR})
if(NOT DEFINED EXACT)
  set(EXACT OFF)
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/version -B ${BINARY_DIR}
          -DCMAKE_PREFIX_PATH=${PREFIX} -DORIENT_REQUEST=${REQUEST} -DORIENT_EXACT=${EXACT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
set(what "find_package(orient ${REQUEST}")
if(EXACT)
  string(APPEND what " EXACT")
endif()
string(APPEND what ") against orient ${VERSION}")
if(EXPECT STREQUAL "found")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: expected to succeed, the configure failed:\n${all}")
  endif()
  if(NOT all MATCHES "orient-version-request: found ${VERSION}\n")
    message(FATAL_ERROR "${what}: succeeded but did not find version ${VERSION}:\n${all}")
  endif()
elseif(EXPECT STREQUAL "rejected")
  if(rc EQUAL 0)
    message(FATAL_ERROR "${what}: expected to fail (SameMajorVersion), the configure succeeded:\n${all}")
  endif()
  # The failure must be the version check's, with the installed config considered and refused.
  string(REGEX REPLACE "[ \n]+" " " flat "${all}")
  if(NOT flat MATCHES "considered but not accepted" OR NOT flat MATCHES "version: ${VERSION}")
    message(FATAL_ERROR "${what}: failed, but not because of the version:\n${all}")
  endif()
else()
  message(FATAL_ERROR "EXPECT must be found or rejected, not '${EXPECT}'")
endif()
message(STATUS "${what}: ${EXPECT}, as it should be")
