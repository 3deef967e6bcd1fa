# Google Benchmark suite and the measure tools; scripts/bench and scripts/experiments build
# and run them. ctest only checks that each binary runs (one short repetition or a few
# looks), never its timings.
find_package(benchmark REQUIRED)

# somod_bench(NAME LIBRARY SOURCES... SMOKE ARGS...): a benchmark or measure binary linked
# with LIBRARY, and its ctest smoke run with ARGS.
function(somod_bench name library)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "SMOKE")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${library} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}"
    SOMOD_RESOURCE_DIR="${SOMOD_RESOURCE_DIR}")
  somod_warnings(${name})
  add_test(NAME bench.${name}_smoke COMMAND ${name} ${arg_SMOKE})
  set_tests_properties(bench.${name}_smoke PROPERTIES LABELS bench)
endfunction()

somod_bench(formats_bench somod::formats formats_bench.cpp SMOKE --benchmark_min_time=0.001)

if(TARGET somod::runtime)
  find_package(nlohmann_json 3 REQUIRED)
  somod_bench(runtime_bench somod::runtime runtime_bench.cpp
    SMOKE --benchmark_min_time=0.001 --benchmark_filter=BM_Tick/10/)
  somod_bench(perception_bench somod::runtime perception_bench.cpp
    SMOKE --benchmark_min_time=0.001 --benchmark_filter=BM_PerceptionStep1D|BM_Predict|BM_Features)
  somod_bench(retina_bench somod::runtime retina_bench.cpp
    SMOKE --benchmark_min_time=0.001 --benchmark_filter=BM_Retina/64/1/10/|BM_RetinaScene/10)
  somod_bench(classifier_bench somod::runtime classifier_bench.cpp
    SMOKE --benchmark_min_time=0.001 --benchmark_filter=BM_Train/3/|BM_PredictBatch/3/|BM_TimeToTarget/3/70/)
  somod_bench(service_bench somod::runtime service_bench.cpp
    SMOKE --benchmark_min_time=0.001 --benchmark_filter=/1/real_time$)

  # The paper's route to 2D retinas, an OpenGL Z-buffer through EGL, as a peer of our rays:
  # only here, never in the runtime. Built when the EGL and OpenGL (glvnd) libraries are.
  find_package(OpenGL COMPONENTS OpenGL EGL)
  if(OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND)
    somod_bench(gl_depth_bench somod::runtime gl_depth_bench.cpp gl_depth.cpp
      SMOKE --benchmark_min_time=0.001 --benchmark_filter=/10/64/)
    target_link_libraries(gl_depth_bench PRIVATE OpenGL::OpenGL OpenGL::EGL)
  endif()

  # Perception quality (not speed): scripts/experiments runs it in full, ctest a few looks.
  somod_bench(perception_measures somod::runtime perception_measures.cpp measures_placements.cpp
    SMOKE --placements 1 --looks 4)
  target_link_libraries(perception_measures PRIVATE nlohmann_json::nlohmann_json)

  # scripts/experiments --smoke: every step of the experiments once, tiny, in its own folder.
  add_test(NAME bench.experiments_smoke COMMAND ${SOMOD_SOURCE_DIR}/scripts/experiments --smoke)
  set_tests_properties(bench.experiments_smoke PROPERTIES LABELS bench
    ENVIRONMENT "SOMOD_NO_BUILD=1;SOMOD_BUILD_DIR=${CMAKE_BINARY_DIR};SOMOD_EXPERIMENTS_OUT=${CMAKE_CURRENT_BINARY_DIR}/experiments-smoke")

  # The experiments' plots and picture rows, drawn with OpenCV.
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  add_executable(plot plot.cpp)
  target_link_libraries(plot PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
  target_include_directories(plot PRIVATE ${OpenCV_INCLUDE_DIRS})
  somod_warnings(plot)
endif()

# The world viewport with a crowd, in a real window: needs a display (scripts/bench and
# scripts/test give it Xvfb).
if(TARGET somod::modeler)
  somod_bench(viewport_bench somod::modeler viewport_bench.cpp
    SMOKE --benchmark_min_time=0.001 --benchmark_filter=BM_ViewportFrame/1/)
  target_include_directories(viewport_bench PRIVATE ${SOMOD_SOURCE_DIR}/tests/modeler)
endif()
