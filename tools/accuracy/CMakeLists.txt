# accuracy_table: measures every function's error against the 113-bit reference (tests/reference/)
# on random and adversarial inputs, next to GLM and Eigen, and writes docs/accuracy.md.
# accuracy_doc: runs it and regenerates docs/accuracy.md in the source tree.
#
# Function families are separate sources (foundation_rows.cpp, ...), registered with
# ORIENT_ACCURACY_FAMILY (report.hpp): a new family is a new .cpp file in this directory.
# Boost, glm::glm and Eigen3::Eigen come from cmake/peer_libraries.cmake.

file(GLOB ORIENT_ACCURACY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(accuracy_table ${ORIENT_ACCURACY_SOURCES})
target_include_directories(accuracy_table PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accuracy_table PRIVATE orient::orient orient_warnings orient_reference Boost::headers glm::glm Eigen3::Eigen)
string(TOUPPER "${CMAKE_BUILD_TYPE}" ORIENT_ACCURACY_BUILD_TYPE_UPPER)
target_compile_definitions(accuracy_table PRIVATE
  ORIENT_ACCURACY_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  ORIENT_ACCURACY_FLAGS="${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${ORIENT_ACCURACY_BUILD_TYPE_UPPER}}")

find_package(Python3 COMPONENTS Interpreter QUIET)
set(readme_update)
if(Python3_Interpreter_FOUND)
  # README.md shows the summary table: refresh its copy from the document just written.
  set(readme_update COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/update_readme.py)
endif()
add_custom_target(accuracy_doc
  COMMAND accuracy_table --output ${PROJECT_SOURCE_DIR}/docs/accuracy.md
          --command "cmake --build <build-dir> --target accuracy_doc"
  ${readme_update}
  DEPENDS accuracy_table
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Measuring accuracy against the 113-bit reference and writing docs/accuracy.md"
  VERBATIM)
