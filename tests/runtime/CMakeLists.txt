add_executable(runtime_tests
  geometry_test.cpp
  kinematics_test.cpp
  memory_test.cpp
  classifier_test.cpp
  pacing_test.cpp
  random_test.cpp
  reachability_test.cpp
  perceiver_test.cpp
  regions_test.cpp
  retina_test.cpp
  strip_features_test.cpp
  glimpse_features_test.cpp
  scenario_test.cpp
  search_test.cpp
  service_test.cpp
  threads_test.cpp
)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(runtime_tests PRIVATE somod::runtime GTest::gtest_main OpenMP::OpenMP_CXX)
target_compile_definitions(runtime_tests PRIVATE
  SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}"
  SOMOD_TESTS_DIR="${SOMOD_TESTS_DIR}"
  SOMOD_RESOURCE_DIR="${SOMOD_RESOURCE_DIR}")
target_include_directories(runtime_tests PRIVATE ${SOMOD_TESTS_DIR}/formats)
somod_warnings(runtime_tests)
gtest_discover_tests(runtime_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS runtime)
