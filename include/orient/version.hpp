// orient: the library's version, the one source of truth for it. CMakeLists.txt reads the three
// ORIENT_VERSION_* lines below (file(STRINGS) and a regex) and passes them to project(), so the
// CMake package version file, orient.pc and the packages carry the same number (a release also
// updates CHANGELOG.md and the FetchContent example's tag: docs/release.md). Semantic versioning:
// a new major may break code, a new minor adds, a patch fixes.
#pragma once

/// \file
/// The version of orient: macros for the preprocessor, constants in namespace orient.

/// Major version: incremented by a release that may break code written for the previous one.
#define ORIENT_VERSION_MAJOR 0
/// Minor version: incremented by a release that adds to the API without breaking it.
#define ORIENT_VERSION_MINOR 1
/// Patch version: incremented by a release that only fixes bugs.
#define ORIENT_VERSION_PATCH 0
/// The version as a string literal, "major.minor.patch".
#define ORIENT_VERSION_STRING "0.1.0"
/// The version as one integer, major * 10000 + minor * 100 + patch (0.1.0 is 100), for `#if`.
#define ORIENT_VERSION (ORIENT_VERSION_MAJOR * 10000 + ORIENT_VERSION_MINOR * 100 + ORIENT_VERSION_PATCH)

namespace orient {

/// The major version, ORIENT_VERSION_MAJOR, as a constant for code that prefers C++ to macros.
inline constexpr int version_major = ORIENT_VERSION_MAJOR;
/// The minor version, ORIENT_VERSION_MINOR.
inline constexpr int version_minor = ORIENT_VERSION_MINOR;
/// The patch version, ORIENT_VERSION_PATCH.
inline constexpr int version_patch = ORIENT_VERSION_PATCH;
/// The version as one integer, ORIENT_VERSION (major * 10000 + minor * 100 + patch).
inline constexpr int version_number = ORIENT_VERSION;
/// The version string, ORIENT_VERSION_STRING ("major.minor.patch").
inline constexpr const char* version_string = ORIENT_VERSION_STRING;

}  // namespace orient
