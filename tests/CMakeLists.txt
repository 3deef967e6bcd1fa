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
  if(SOMOD_BUILD_MODELER)
    add_subdirectory(modeler)
  endif()
endif()
# Use from other programs: the docs check, the C API from C, the Python module, the
# numbered examples, and a downstream project built against an installed prefix.
if(SOMOD_BUILD_TESTS)
  add_subdirectory(docs)
endif()
if(SOMOD_BUILD_TESTS AND SOMOD_BUILD_RUNTIME)
  add_subdirectory(c)
  if(SOMOD_BUILD_PYTHON)
    add_subdirectory(python)
  endif()
  add_subdirectory(${SOMOD_SAMPLES_DIR}/examples ${CMAKE_BINARY_DIR}/examples)
  if(Python3_Interpreter_FOUND)
    add_test(NAME consumer.install
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.py
              --build ${CMAKE_BINARY_DIR} --source ${SOMOD_SOURCE_DIR}
              --work ${CMAKE_CURRENT_BINARY_DIR}/consumer)
    set_tests_properties(consumer.install PROPERTIES LABELS consumer RUN_SERIAL TRUE TIMEOUT 1800)
  endif()
endif()
if(SOMOD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SOMOD_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
