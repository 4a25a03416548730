# libFuzzer targets (fuzz/README.md): one executable per public entry-point family, built with
# clang's -fsanitize=fuzzer,address,undefined. Not tests: ctest never runs them; CI runs
# fuzz/run_fuzzers.sh as its own step.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ORIENT_BUILD_FUZZERS needs clang++ (libFuzzer); use the 'fuzz' preset")
endif()

set(ORIENT_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
file(GLOB ORIENT_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source IN LISTS ORIENT_FUZZ_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE orient::orient orient_warnings)
  # The fuzzers feed invalid input to the unchecked fast paths on purpose (their contract is "no
  # UB, NaN out"), so orient's debug assertions are off; libstdc++'s bounds assertions are on, so
  # that an out-of-range std::vector index is caught even where ASan cannot see it (capacity).
  target_compile_definitions(${name} PRIVATE ORIENT_ENABLE_ASSERTS=0 _GLIBCXX_ASSERTIONS)
  target_compile_options(${name} PRIVATE ${ORIENT_FUZZ_FLAGS})
  # The sanitizers' checks keep clang from vectorising batch.hpp's loops, and clang reports each
  # loop it was asked to vectorise (vectorize(assume_safety)) and could not: a remark on speed, not
  # correctness, and the fuzzers are not timed.
  target_compile_options(${name} PRIVATE -Wno-pass-failed)
  target_link_options(${name} PRIVATE ${ORIENT_FUZZ_FLAGS})
endforeach()
