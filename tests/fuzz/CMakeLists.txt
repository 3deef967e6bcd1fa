# libFuzzer targets (clang only), one per input the project reads: objects, worlds,
# behaviours, missions, perception protocol frames and trained models. Each is seeded from
# samples/ and the golden invalid files; ctest runs each for a short while (scripts/fuzz
# runs one for long). The corpus each one grows is kept in the build folder, the seed
# folders are only read.
# In the suite each fuzzer makes a fixed number of runs from a fixed seed, so that what CI
# explores is what a developer explored before (within a time bound).
set(SOMOD_FUZZ_RUNS 10000 CACHE STRING "Inputs ctest runs each fuzzer on")
set(SOMOD_FUZZ_SECONDS 120 CACHE STRING "Longest ctest runs each fuzzer (seconds)")

# somod_fuzzer(NAME MAX_LEN LIBRARY SEED_DIR...)
function(somod_fuzzer name max_len library)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${library})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  somod_warnings(fuzz_${name})
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${corpus})
  # What scripts/fuzz needs to run the target for long: its corpus, seeds and limits.
  string(REPLACE ";" " " seeds "${ARGN}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${name}.args
       "-max_len=${max_len} ${corpus} ${seeds}\n")
  add_test(NAME fuzz.${name}
    COMMAND fuzz_${name} -seed=1 -runs=${SOMOD_FUZZ_RUNS} -max_total_time=${SOMOD_FUZZ_SECONDS}
            -timeout=10 -rss_limit_mb=2048
            -max_len=${max_len} -print_final_stats=1 ${corpus} ${ARGN})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz
    ENVIRONMENT "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endfunction()

set(invalid ${SOMOD_SOURCE_DIR}/tests/formats/invalid)
somod_fuzzer(object_reader 65536 somod::formats
  ${SOMOD_SOURCE_DIR}/samples/objects ${invalid} ${SOMOD_SOURCE_DIR}/tests/formats/migrate)
somod_fuzzer(behaviour_parser 16384 somod::formats
  ${CMAKE_CURRENT_SOURCE_DIR}/seeds/behaviours)
somod_fuzzer(mission_parser 16384 somod::formats
  ${SOMOD_SOURCE_DIR}/samples/missions ${SOMOD_SOURCE_DIR}/tests/runtime/worlds)
if(SOMOD_BUILD_RUNTIME)
  somod_fuzzer(world_reader 65536 somod::runtime
    ${SOMOD_SOURCE_DIR}/samples/worlds ${SOMOD_SOURCE_DIR}/tests/runtime/worlds)
  # Relative references in fuzzed worlds resolve to the sample objects and missions.
  target_compile_definitions(fuzz_world_reader PRIVATE
    SOMOD_FUZZ_WORLD_PATH="${SOMOD_SOURCE_DIR}/samples/worlds/fuzz.world.json")
  somod_fuzzer(protocol 65536 somod::runtime ${CMAKE_CURRENT_SOURCE_DIR}/seeds/protocol)
  target_include_directories(fuzz_protocol PRIVATE ${SOMOD_SOURCE_DIR}/runtime/src/service)
  somod_fuzzer(model_loader 65536 somod::runtime ${CMAKE_CURRENT_SOURCE_DIR}/seeds/models)
endif()
