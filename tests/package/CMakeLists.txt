# Package tests: orient installed and found with find_package, used with add_subdirectory and
# with FetchContent, from a separate project with -Werror, in C++17 and C++20; pkg-config too.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP orient_installed)

set(modes find_package add_subdirectory)
find_program(GIT_EXECUTABLE git)
if(GIT_EXECUTABLE AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  list(APPEND modes fetchcontent)  # FetchContent clones the committed tree of this checkout
endif()
foreach(mode IN LISTS modes)
  foreach(std 17 20)
    set(name package.${mode}.cxx${std})
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND}
             -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/${mode}-${std}
             -DCXX=${CMAKE_CXX_COMPILER} -DSTD=${std} -DPREFIX=${prefix}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
    set_tests_properties(${name} PROPERTIES LABELS package)
    if(mode STREQUAL "find_package")
      set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED orient_installed)
    endif()
  endforeach()
endforeach()

find_program(PKG_CONFIG_EXECUTABLE pkg-config)
if(PKG_CONFIG_EXECUTABLE)
  add_test(NAME package.pkg_config COMMAND sh -c
    "cflags=$(PKG_CONFIG_PATH='${prefix}/share/pkgconfig' '${PKG_CONFIG_EXECUTABLE}' --cflags orient) && \
     '${CMAKE_CXX_COMPILER}' -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror $cflags \
     '${CMAKE_CURRENT_SOURCE_DIR}/consumer/main.cpp' -o '${CMAKE_CURRENT_BINARY_DIR}/pc_consumer' && \
     '${CMAKE_CURRENT_BINARY_DIR}/pc_consumer'")
  set_tests_properties(package.pkg_config PROPERTIES FIXTURES_REQUIRED orient_installed LABELS package)
endif()
