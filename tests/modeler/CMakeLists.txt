# Modeler tests (QtTest). Each runs under the one Xvfb server of scripts/test; those that
# open no window also run on the offscreen platform.
find_package(Qt5 REQUIRED COMPONENTS Test)

set(CMAKE_AUTOMOC ON)

function(somod_modeler_test name)
  add_executable(${name} ${name}.cpp modeler_test_util.h)
  target_link_libraries(${name} PRIVATE somod::modeler Qt5::Test)
  target_compile_definitions(${name} PRIVATE
    SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}"
    SOMOD_TESTS_DIR="${SOMOD_TESTS_DIR}"
    SOMOD_RESOURCE_DIR="${SOMOD_RESOURCE_DIR}"
    SOMOD_MODELER_EXE="$<TARGET_FILE:somod-modeler>"
    SOMOD_CLI_EXE="$<TARGET_FILE:somod>"
    SOMOD_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  somod_warnings(${name})
  add_test(NAME modeler.${name} COMMAND ${name})
  set_tests_properties(modeler.${name} PROPERTIES LABELS modeler)
endfunction()

# Tests that render with OpenGL (Mesa's llvmpipe on Xvfb). Under AddressSanitizer they run
# without leak detection: llvmpipe's JIT-compiled shaders allocate memory that
# LeakSanitizer cannot attribute to any library (an "unknown module"), so it can be neither
# suppressed by name nor told from a leak of ours. The other modeler tests keep it.
function(somod_gl_tests)
  if(SOMOD_SANITIZE MATCHES "address")
    foreach(name ${ARGN})
      set_tests_properties(modeler.${name} PROPERTIES
        ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
    endforeach()
  endif()
endfunction()

somod_modeler_test(document_test)
somod_modeler_test(references_test)
somod_modeler_test(viewport_test)
somod_modeler_test(samples_test)
somod_modeler_test(app_process_test)
add_dependencies(app_process_test somod-modeler)
somod_modeler_test(window_test)
somod_modeler_test(kinematics_test)
somod_modeler_test(preview_test)
somod_modeler_test(undo_property_test)
somod_modeler_test(save_faults_test)
somod_modeler_test(world_document_test)
somod_modeler_test(world_run_test)
add_dependencies(world_run_test somod)
somod_modeler_test(world_edit_test)
add_dependencies(world_edit_test somod-modeler)
# It reads the exported videos back with OpenCV.
find_package(OpenCV REQUIRED COMPONENTS core videoio)
target_link_libraries(world_edit_test PRIVATE opencv_core opencv_videoio)
somod_gl_tests(viewport_test samples_test app_process_test window_test preview_test
  save_faults_test world_run_test world_edit_test)
