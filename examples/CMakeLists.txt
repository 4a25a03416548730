# Console examples (each one also runs as a ctest test), and the GLFW gimbal-lock demo when its
# dependencies are present.
add_executable(quickstart quickstart.cpp)
target_link_libraries(quickstart PRIVATE orient::orient orient_warnings)
if(ORIENT_BUILD_TESTS)
  add_test(NAME example.quickstart COMMAND quickstart)
  set_tests_properties(example.quickstart PROPERTIES
    PASS_REGULAR_EXPRESSION "rotate\\(q, x\\) = \\(0.000, 1.000, 0.000\\).*maps z to \\(0.000, 0.000, -1.000\\).*reflection")
endif()

add_executable(tour tour.cpp)
target_link_libraries(tour PRIVATE orient::orient orient_warnings)
if(ORIENT_BUILD_TESTS)
  add_test(NAME example.tour COMMAND tour)
  set_tests_properties(example.tour PROPERTIES PASS_REGULAR_EXPRESSION "tour: ok")
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    add_test(NAME example.tour_in_readme
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/readme_excerpt.py
                     ${CMAKE_CURRENT_SOURCE_DIR}/tour.cpp ${PROJECT_SOURCE_DIR}/README.md)
  endif()
endif()

# ---- gimbal_demo: the GLFW + OpenGL 3.3 + Dear ImGui viewer (examples/gimbal_demo/) -------------
# Built only when its dependencies are present (Debian: libglfw3-dev libimgui-dev libepoxy-dev
# libstb-dev); its gui tests need xvfb, xauth and xdotool at test time.
find_package(glfw3 3.3 QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
  pkg_check_modules(EPOXY QUIET IMPORTED_TARGET epoxy)
endif()
find_path(STB_INCLUDE_DIR stb_image_write.h PATHS /usr/include/stb PATH_SUFFIXES stb)
find_library(STB_LIBRARY stb)
set(gimbal_demo_missing)
if(NOT glfw3_FOUND)
  list(APPEND gimbal_demo_missing "glfw3 >= 3.3 (libglfw3-dev)")
endif()
if(NOT IMGUI_FOUND)
  list(APPEND gimbal_demo_missing "imgui via pkg-config (libimgui-dev)")
endif()
if(NOT EPOXY_FOUND)
  list(APPEND gimbal_demo_missing "epoxy via pkg-config (libepoxy-dev)")
endif()
if(NOT STB_INCLUDE_DIR OR NOT STB_LIBRARY)
  list(APPEND gimbal_demo_missing "stb_image_write.h and libstb (libstb-dev)")
endif()
if(gimbal_demo_missing)
  list(JOIN gimbal_demo_missing ", " gimbal_demo_missing_text)
  message(STATUS "gimbal_demo: NOT built, missing ${gimbal_demo_missing_text}")
else()
  message(STATUS "gimbal_demo: building the GLFW demo (imgui ${IMGUI_VERSION}, epoxy ${EPOXY_VERSION})")
  add_executable(gimbal_demo
    gimbal_demo/main.cpp gimbal_demo/cli.cpp gimbal_demo/orientation.cpp gimbal_demo/scene.cpp)
  target_include_directories(gimbal_demo SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  target_link_libraries(gimbal_demo PRIVATE orient::orient orient_warnings
                        glfw PkgConfig::IMGUI PkgConfig::EPOXY ${STB_LIBRARY} ${CMAKE_DL_LIBS})
  if(ORIENT_BUILD_TESTS)
    # (own binary directory: build/examples/gimbal_demo is the executable)
    add_subdirectory(gimbal_demo/tests ${CMAKE_CURRENT_BINARY_DIR}/gimbal_demo_tests)
  endif()
endif()
