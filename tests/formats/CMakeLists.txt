add_executable(formats_tests
  behaviour_text_test.cpp
  invalid_files_test.cpp
  malformed_input_test.cpp
  migrate_test.cpp
  mission_test.cpp
  positions_test.cpp
  samples_test.cpp
  validator_test.cpp
  world_test.cpp
  random_objects_test.cpp
)
target_link_libraries(formats_tests PRIVATE somod::formats GTest::gtest_main)
target_compile_definitions(formats_tests PRIVATE
  SOMOD_SAMPLES_DIR="${SOMOD_SAMPLES_DIR}"
  SOMOD_TESTS_DIR="${SOMOD_TESTS_DIR}"
  SOMOD_RESOURCE_DIR="${SOMOD_RESOURCE_DIR}")
somod_warnings(formats_tests)
gtest_discover_tests(formats_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS formats)

if(Python3_Interpreter_FOUND AND TARGET somod)
  add_test(NAME formats.schema
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/schema_test.py
            --resources ${SOMOD_RESOURCE_DIR} --samples ${SOMOD_SAMPLES_DIR}
            --invalid ${CMAKE_CURRENT_SOURCE_DIR}/invalid --somod $<TARGET_FILE:somod>)
  set_tests_properties(formats.schema PROPERTIES LABELS formats)
endif()
if(Python3_Interpreter_FOUND)
  add_test(NAME formats.meshes_reproducible
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/meshes_test.py
            ${SOMOD_SOURCE_DIR}/scripts/make-meshes ${SOMOD_SAMPLES_DIR}/meshes)
  set_tests_properties(formats.meshes_reproducible PROPERTIES LABELS formats)
endif()
