# gimbal_demo gui tests (label gui): scripted scenarios, each under its own Xvfb (run_gui_test.sh picks a
# free display with -displayfd, so parallel ctest runs do not collide). Exit 77 = skipped: no X server.
add_executable(gimbal_demo_png_check png_check.cpp)
target_include_directories(gimbal_demo_png_check SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(gimbal_demo_png_check PRIVATE orient_warnings ${STB_LIBRARY})

set(gimbal_demo_scenarios
  no_display bad_arguments gimbal_colours lock_at_90 no_lock_at_20 interpolate_differs script xdotool_keys frame_time)
foreach(scenario IN LISTS gimbal_demo_scenarios)
  add_test(NAME gui.gimbal_demo.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh ${scenario} $<TARGET_FILE:gimbal_demo>
                   $<TARGET_FILE:gimbal_demo_png_check> ${CMAKE_CURRENT_BINARY_DIR}/${scenario})
  set_tests_properties(gui.gimbal_demo.${scenario} PROPERTIES
    LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 180)
endforeach()
# The frame-time measurement is only meaningful when the machine is not also running the others.
set_tests_properties(gui.gimbal_demo.frame_time PROPERTIES RUN_SERIAL ON)
