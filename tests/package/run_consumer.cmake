# cmake -P driver: configures, builds and runs tests/package/consumer in one mode.
# Inputs: MODE, SOURCE_DIR (orient), BINARY_DIR (scratch), CXX, STD, PREFIX (find_package).
file(REMOVE_RECURSE ${BINARY_DIR})
set(args -S ${SOURCE_DIR}/tests/package/consumer -B ${BINARY_DIR}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_CXX_STANDARD=${STD} -DCMAKE_CXX_STANDARD_REQUIRED=ON
    -DCMAKE_CXX_EXTENSIONS=OFF -DORIENT_MODE=${MODE} -DORIENT_SOURCE_DIR=${SOURCE_DIR})
if(MODE STREQUAL "find_package")
  list(APPEND args -DCMAKE_PREFIX_PATH=${PREFIX})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} ${args} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer configure failed (${MODE}, C++${STD})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer build failed (${MODE}, C++${STD})")
endif()
execute_process(COMMAND ${BINARY_DIR}/consumer RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer run failed (${MODE}, C++${STD})")
endif()
