# Google Benchmark suite; scripts/bench builds and runs it. ctest only checks that each
# benchmark binary runs (one short repetition), never its timings.
find_package(benchmark REQUIRED)

add_executable(formats_bench formats_bench.cpp)
target_link_libraries(formats_bench PRIVATE somod::formats benchmark::benchmark)
target_compile_definitions(formats_bench PRIVATE SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}"
  SOMOD_RESOURCE_DIR="${SOMOD_RESOURCE_DIR}")
somod_warnings(formats_bench)
add_test(NAME bench.formats_smoke COMMAND formats_bench --benchmark_min_time=0.001)
set_tests_properties(bench.formats_smoke PROPERTIES LABELS bench)

if(TARGET somod::runtime)
  add_executable(runtime_bench runtime_bench.cpp)
  target_link_libraries(runtime_bench PRIVATE somod::runtime benchmark::benchmark)
  target_compile_definitions(runtime_bench PRIVATE SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}")
  somod_warnings(runtime_bench)
  add_test(NAME bench.runtime_smoke COMMAND runtime_bench --benchmark_min_time=0.001 --benchmark_filter=BM_Tick/10/)
  set_tests_properties(bench.runtime_smoke PROPERTIES LABELS bench)

  add_executable(perception_bench perception_bench.cpp)
  target_link_libraries(perception_bench PRIVATE somod::runtime benchmark::benchmark)
  target_compile_definitions(perception_bench PRIVATE SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}")
  somod_warnings(perception_bench)
  add_test(NAME bench.perception_smoke COMMAND perception_bench --benchmark_min_time=0.001
           --benchmark_filter=BM_PerceptionStep1D|BM_Predict)
  set_tests_properties(bench.perception_smoke PROPERTIES LABELS bench)

  # Perception quality (not speed): scripts/bench runs it in full, ctest a few looks.
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(perception_measures perception_measures.cpp)
  target_link_libraries(perception_measures PRIVATE somod::runtime nlohmann_json::nlohmann_json)
  target_compile_definitions(perception_measures PRIVATE SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}")
  somod_warnings(perception_measures)
  add_test(NAME bench.perception_measures_smoke COMMAND perception_measures --placements 2 --looks 4)
  set_tests_properties(bench.perception_measures_smoke PROPERTIES LABELS bench)

  add_executable(retina_bench retina_bench.cpp)
  target_link_libraries(retina_bench PRIVATE somod::runtime benchmark::benchmark)
  target_compile_definitions(retina_bench PRIVATE SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}")
  somod_warnings(retina_bench)
  add_test(NAME bench.retina_smoke COMMAND retina_bench --benchmark_min_time=0.001
           --benchmark_filter=BM_Retina/64/1/10/|BM_RetinaScene/10)
  set_tests_properties(bench.retina_smoke PROPERTIES LABELS bench)

  add_executable(classifier_bench classifier_bench.cpp)
  target_link_libraries(classifier_bench PRIVATE somod::runtime benchmark::benchmark)
  target_compile_definitions(classifier_bench PRIVATE SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}")
  somod_warnings(classifier_bench)
  add_test(NAME bench.classifier_smoke COMMAND classifier_bench --benchmark_min_time=0.001
           --benchmark_filter=BM_Train/3/|BM_PredictBatch/3/)
  set_tests_properties(bench.classifier_smoke PROPERTIES LABELS bench)

  # The paper's route to 2D retinas, an OpenGL Z-buffer through EGL, as a peer of our rays:
  # only here, never in the runtime. Built when the EGL and OpenGL (glvnd) libraries are.
  find_package(OpenGL COMPONENTS OpenGL EGL)
  if(OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND)
    add_executable(gl_depth_bench gl_depth_bench.cpp gl_depth.cpp)
    target_link_libraries(gl_depth_bench PRIVATE somod::runtime benchmark::benchmark
                          OpenGL::OpenGL OpenGL::EGL)
    target_compile_definitions(gl_depth_bench PRIVATE SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}")
    somod_warnings(gl_depth_bench)
    add_test(NAME bench.gl_depth_smoke COMMAND gl_depth_bench --benchmark_min_time=0.001
             --benchmark_filter=/10/64/)
    set_tests_properties(bench.gl_depth_smoke PROPERTIES LABELS bench)
  endif()

  add_executable(service_bench service_bench.cpp)
  target_link_libraries(service_bench PRIVATE somod::runtime benchmark::benchmark)
  target_compile_definitions(service_bench PRIVATE SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}")
  somod_warnings(service_bench)
  add_test(NAME bench.service_smoke COMMAND service_bench --benchmark_min_time=0.001 --benchmark_filter=/1/real_time$)
  set_tests_properties(bench.service_smoke PROPERTIES LABELS bench)
endif()

