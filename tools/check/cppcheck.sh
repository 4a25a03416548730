#!/usr/bin/env bash
# cppcheck 2.10 over the library headers and the tests: warnings, style, performance and portability
# findings are errors. The headers are checked through the tests that include them (and on their
# own), so templates are checked as instantiated.
# Suppressed everywhere: useStlAlgorithm (a raw loop is often the clearer spelling in numerical code).
# Suppressed in tests only, as false positives of cppcheck 2.10 measured on this tree:
#   assignBoolToFloat   it types `std::is_same_v<T, float> ? 1e-4 : 1e-10` as bool
#   unreadVariable      writes through operator[] / proxy references are read back by EXPECT_EQ
#   unusedStructMember  members used through aggregate initialisation and pointers to members
#   knownConditionTrueFalse  the constexpr and assertions-off tests check conditions known at compile time on purpose
set -euo pipefail
cd "$(dirname "$0")/../.."
cppcheck --std=c++17 --language=c++ \
  --enable=warning,style,performance,portability --inline-suppr --error-exitcode=1 -q -j 2 \
  --library=googletest --library=tools/check/cppcheck-gtest.cfg \
  --suppress=missingIncludeSystem --suppress=missingInclude \
  --suppress=useStlAlgorithm \
  --suppress='assignBoolToFloat:tests/*' --suppress='unreadVariable:tests/*' \
  --suppress='unusedStructMember:tests/*' --suppress='knownConditionTrueFalse:tests/*' \
  --template='{file}:{line}: {severity} [{id}] {message}' \
  -I include -I tests \
  include/orient/*.hpp tests/*.cpp
echo "cppcheck: clean"
