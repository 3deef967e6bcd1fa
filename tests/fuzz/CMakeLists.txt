# libFuzzer targets (clang only), seeded from samples/. ctest runs each for a short while;
# the corpus each one grows is kept in the build folder, the seed folders are only read.
set(SOMOD_FUZZ_SECONDS 30 CACHE STRING "How long ctest runs each fuzzer (seconds)")

function(somod_fuzzer name max_len)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE somod::formats)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  somod_warnings(fuzz_${name})
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${corpus})
  add_test(NAME fuzz.${name}
    COMMAND fuzz_${name} -max_total_time=${SOMOD_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
            -max_len=${max_len} ${corpus} ${ARGN})
  set_tests_properties(fuzz.${name} PROPERTIES ENVIRONMENT "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endfunction()

somod_fuzzer(object_reader 65536
  ${SOMOD_SOURCE_DIR}/samples/objects ${SOMOD_SOURCE_DIR}/tests/formats/invalid
  ${SOMOD_SOURCE_DIR}/tests/formats/migrate)
somod_fuzzer(behaviour_parser 16384
  ${CMAKE_CURRENT_SOURCE_DIR}/seeds/behaviours ${SOMOD_SOURCE_DIR}/samples/missions)
