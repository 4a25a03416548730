# orient from its git repository at a release tag: replace the URL with that of orient's repository.
cmake_minimum_required(VERSION 3.20)
project(my_app LANGUAGES CXX)

include(FetchContent)
set(ORIENT_GIT_REPOSITORY "https://example.com/orient.git" CACHE STRING "orient's git repository")
FetchContent_Declare(orient
  GIT_REPOSITORY ${ORIENT_GIT_REPOSITORY}
  GIT_TAG v0.1.0
  GIT_SHALLOW TRUE)
FetchContent_MakeAvailable(orient)

add_executable(my_app main.cpp)
target_link_libraries(my_app PRIVATE orient::orient)
