# CPack: a Debian package (liborient-dev, Architecture all) and a .tar.gz of the install tree, both
# with the version of project(), which comes from include/orient/version.hpp. Included from
# CMakeLists.txt when orient is the top-level project. docs/release.md; tools/release/check_deb.sh
# builds, installs and removes the .deb.
#   cmake -S . -B build/package -DORIENT_BUILD_TESTS=OFF -DORIENT_BUILD_EXAMPLES=OFF \
#         -DORIENT_BUILD_BENCHMARKS=OFF -DORIENT_BUILD_TOOLS=OFF
#   cd build/package && cpack -G DEB && cpack -G TGZ
set(ORIENT_PACKAGE_MAINTAINER "orient maintainers <maintainers@orient.invalid>"
    CACHE STRING "The Maintainer field of the .deb (name <email>)")

set(CPACK_PACKAGE_NAME orient)
set(CPACK_PACKAGE_VENDOR "orient")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# The synopsis of the .deb (at most 80 characters there, so not PROJECT_DESCRIPTION).
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "header-only C++17 rotation library: quaternions, Euler angles, matrices")
set(CPACK_PACKAGE_CONTACT "${ORIENT_PACKAGE_MAINTAINER}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_RESOURCE_FILE_README ${PROJECT_SOURCE_DIR}/README.md)
# orient-<version>.tar.gz unpacks to orient-<version>/{include,share}: no system name, since the
# contents are the same everywhere.
set(CPACK_PACKAGE_FILE_NAME orient-${PROJECT_VERSION})
set(CPACK_GENERATOR DEB TGZ)
set(CPACK_SOURCE_GENERATOR "")
# A build tree's own files must never end up in a package: only the install rules count.
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};${PROJECT_NAME};ALL;/")
set(CPACK_PACKAGE_CHECKSUM SHA256)

# Debian: a -dev package as Debian names header-only libraries, installed under /usr, with no
# dependencies (a C++17 compiler is all it needs; glm, Eigen and fmt are needed only by the optional
# adapter headers orient/glm.hpp, orient/eigen.hpp and orient/io.hpp's fmt part, hence Suggests).
set(CPACK_DEBIAN_PACKAGE_NAME liborient-dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # liborient-dev_<version>_all.deb
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${ORIENT_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libglm-dev, libeigen3-dev, libfmt-dev")
# The Description field's body (CPack adds the synopsis, CPACK_PACKAGE_DESCRIPTION_SUMMARY, and the
# leading spaces Debian wants; an empty line becomes " .").
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "orient is a header-only C++17 library for rotations: quaternions, Euler angles in all 24
conventions, rotation matrices, transforms and camera matrices, interpolation (slerp, squad,
Bezier and B-spline curves), rotation averaging and estimation, and batch kernels, with
documented error bounds.

This package contains the headers, a CMake package (find_package(orient)) and a pkg-config
file (orient.pc).")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)  # no binaries: neither dpkg-shlibdeps nor file(1) is needed

include(CPack)
