# Package tests: orient installed and found with find_package, used with add_subdirectory and
# with FetchContent, from a separate project with -Werror, in C++17 and C++20; pkg-config too; the
# version the package config and orient.pc report, and which requested versions they accept.
# (The .deb, the single header and the README's FetchContent snippet: tools/release/.)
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

# The package version file (SameMajorVersion): a newer major or a newer minor than the installed
# one is refused, an older minor of the same major and the exact version are accepted.
set(major ${PROJECT_VERSION_MAJOR})
set(minor ${PROJECT_VERSION_MINOR})
math(EXPR next_major "${major} + 1")
math(EXPR next_minor "${minor} + 1")
set(older_minor 0)
if(minor GREATER 0)
  math(EXPR older_minor "${minor} - 1")
endif()
set(requests
  "newer_major|${next_major}|OFF|rejected"
  "newer_minor|${major}.${next_minor}|OFF|rejected"
  "older_minor|${major}.${older_minor}|OFF|found"
  "same_major|${major}|OFF|found"
  "exact|${PROJECT_VERSION}|ON|found")
if(major GREATER 0)
  math(EXPR older_major "${major} - 1")
  list(APPEND requests "older_major|${older_major}.0|OFF|rejected")
endif()
foreach(request IN LISTS requests)
  string(REPLACE "|" ";" fields "${request}")
  list(GET fields 0 label)
  list(GET fields 1 version)
  list(GET fields 2 exact)
  list(GET fields 3 expect)
  set(name package.version.${label})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND}
           -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/version-${label}
           -DPREFIX=${prefix} -DREQUEST=${version} -DEXACT=${exact} -DEXPECT=${expect}
           -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_version_request.cmake)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED orient_installed LABELS package)
endforeach()

find_program(PKG_CONFIG_EXECUTABLE pkg-config)
if(PKG_CONFIG_EXECUTABLE)
  add_test(NAME package.pkg_config COMMAND sh -c
    "cflags=$(PKG_CONFIG_PATH='${prefix}/share/pkgconfig' '${PKG_CONFIG_EXECUTABLE}' --cflags orient) && \
     '${CMAKE_CXX_COMPILER}' -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror $cflags \
     '${CMAKE_CURRENT_SOURCE_DIR}/consumer/main.cpp' -o '${CMAKE_CURRENT_BINARY_DIR}/pc_consumer' && \
     '${CMAKE_CURRENT_BINARY_DIR}/pc_consumer'")
  set_tests_properties(package.pkg_config PROPERTIES FIXTURES_REQUIRED orient_installed LABELS package)
  # orient.pc's Version is the project's: --modversion, --exact-version and --atleast-version agree.
  add_test(NAME package.pkg_config.version COMMAND sh -c
    "export PKG_CONFIG_PATH='${prefix}/share/pkgconfig' && pc='${PKG_CONFIG_EXECUTABLE}' && \
     v=$(\"$pc\" --modversion orient) && echo \"orient.pc: version $v\" && \
     test \"$v\" = '${PROJECT_VERSION}' && \"$pc\" --exact-version='${PROJECT_VERSION}' orient && \
     \"$pc\" --atleast-version='${PROJECT_VERSION}' orient && \"$pc\" --atleast-version='${major}.${older_minor}' orient && \
     ! \"$pc\" --atleast-version='${next_major}.0.0' orient && ! \"$pc\" --atleast-version='${major}.${next_minor}' orient")
  set_tests_properties(package.pkg_config.version PROPERTIES FIXTURES_REQUIRED orient_installed LABELS package)
endif()
