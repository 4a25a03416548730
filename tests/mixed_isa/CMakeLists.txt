# The mixed-ISA test (mixed_isa_test.cpp): one probe source compiled with the project flags and
# with -mavx2 -mfma, linked into one executable in both orders, plus a check of the objects'
# symbols (check_symbols.cmake). x86-64 only.
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  return()
endif()

add_library(mixed_isa_base OBJECT probe_base.cpp)
add_library(mixed_isa_avx2 OBJECT probe_avx2.cpp)
target_compile_options(mixed_isa_avx2 PRIVATE -mavx2 -mfma)
foreach(t mixed_isa_base mixed_isa_avx2)
  target_link_libraries(${t} PRIVATE orient::orient orient_warnings)
endforeach()

foreach(order IN ITEMS forward reversed)
  if(order STREQUAL "forward")
    set(exe mixed_isa_test)
    set(objects $<TARGET_OBJECTS:mixed_isa_base> $<TARGET_OBJECTS:mixed_isa_avx2>)
  else()
    set(exe mixed_isa_test_reversed)
    set(objects $<TARGET_OBJECTS:mixed_isa_avx2> $<TARGET_OBJECTS:mixed_isa_base>)
  endif()
  add_executable(${exe} ${objects} mixed_isa_test.cpp probe_main.cpp)
  target_link_libraries(${exe} PRIVATE orient_test_support)
  gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${order}.")
endforeach()

# No orient function may be defined (as a weak, inline symbol) in both objects.
add_test(NAME mixed_isa.no_shared_orient_symbols
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<TARGET_OBJECTS:mixed_isa_base>;$<TARGET_OBJECTS:mixed_isa_avx2>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
