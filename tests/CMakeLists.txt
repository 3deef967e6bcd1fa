# The test suite mirrors the source tree: tests/formats, tests/runtime, tests/modeler, plus
# fuzz/, bench/ and the CLI checks in cli/.
set(SOMOD_SAMPLES_DIR ${SOMOD_SOURCE_DIR}/samples)
set(SOMOD_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Python3 COMPONENTS Interpreter)

if(SOMOD_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(formats)
  if(SOMOD_BUILD_RUNTIME)
    add_subdirectory(runtime)
    add_subdirectory(cli)
  endif()
endif()
# Use from other programs: the C API from C, the Python module, the docs check, the
# numbered examples, and a downstream project built against an installed prefix.
if(SOMOD_BUILD_TESTS AND SOMOD_BUILD_RUNTIME)
  add_subdirectory(c)
endif()
if(SOMOD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SOMOD_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
