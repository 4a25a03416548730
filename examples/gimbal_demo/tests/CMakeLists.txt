# gimbal_demo gui tests (label gui): scripted scenarios, each under its own Xvfb (run_gui_test.sh picks a
# free display with -displayfd, so parallel ctest runs do not collide). Exit 77 = skipped: no X server.
add_executable(gimbal_demo_png_check png_check.cpp)
target_include_directories(gimbal_demo_png_check SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(gimbal_demo_png_check PRIVATE orient_warnings ${STB_LIBRARY})

set(gimbal_demo_scenarios
  no_display bad_arguments gimbal_colours lock_at_90 no_lock_at_20 interpolate_differs script xdotool_keys xdotool_mouse frame_time)
foreach(scenario IN LISTS gimbal_demo_scenarios)
  add_test(NAME gui.gimbal_demo.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh ${scenario} $<TARGET_FILE:gimbal_demo>
                   $<TARGET_FILE:gimbal_demo_png_check> ${CMAKE_CURRENT_BINARY_DIR}/${scenario})
  set_tests_properties(gui.gimbal_demo.${scenario} PROPERTIES
    LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 180)
endforeach()
# The adapter (orientation math) without a window.
add_executable(gimbal_demo_adapter_test adapter_test.cpp ../orientation.cpp ../cli.cpp)
target_include_directories(gimbal_demo_adapter_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gimbal_demo_adapter_test PRIVATE orient::orient orient_warnings)
add_test(NAME gui.gimbal_demo.adapter COMMAND gimbal_demo_adapter_test)
set_tests_properties(gui.gimbal_demo.adapter PROPERTIES LABELS gui TIMEOUT 120)

# The frame-time measurement is only meaningful when the machine is not also running the others.
# The bound it asserts is loose (shared CI machines; far looser for unoptimised or sanitizer builds).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set(gimbal_demo_max_frame_ms 250)
else()
  set(gimbal_demo_max_frame_ms 1000)
endif()
set_tests_properties(gui.gimbal_demo.frame_time PROPERTIES RUN_SERIAL ON
  ENVIRONMENT "GIMBAL_DEMO_MAX_FRAME_MS=${gimbal_demo_max_frame_ms}")
