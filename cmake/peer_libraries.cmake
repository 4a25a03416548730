# GLM and Eigen, the peers that orient's tests, tools and benchmarks compare against. Never needed
# by the library itself. Included once from the top-level CMakeLists.txt, so that the imported
# targets glm::glm and Eigen3::Eigen are visible to tests/, tools/ and bench/ alike.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(glm CONFIG QUIET)
if(NOT TARGET glm::glm)
  # Some GLM packages ship no CMake config: the headers are all that is needed.
  find_path(ORIENT_GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
  add_library(glm::glm INTERFACE IMPORTED)
  target_include_directories(glm::glm INTERFACE ${ORIENT_GLM_INCLUDE_DIR})
endif()
find_package(Boost 1.70 REQUIRED)  # boost::multiprecision (header-only) for the 113-bit reference
