# The somod command line, driven as a user drives it (pytest, Debian's python3-pytest).
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
  )
  set_tests_properties(cli.pytest PROPERTIES
    LABELS cli
    ENVIRONMENT "SOMOD=$<TARGET_FILE:somod>;SOMOD_SAMPLES=${SOMOD_SAMPLES_DIR};SOMOD_TESTS=${SOMOD_TESTS_DIR}")
endif()
