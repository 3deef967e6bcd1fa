# The somod command line, driven as a user drives it (pytest, Debian's python3-pytest). The
# service's tests (somod serve, somod run --perception, the abuse run) are a test of their
# own, so that the ThreadSanitizer build can run just them.
if(Python3_Interpreter_FOUND)
  set(serve_tests test_serve.py test_serve_run.py test_service_abuse.py)
  set(ignored)
  foreach(t ${serve_tests})
    list(APPEND ignored --ignore=${CMAKE_CURRENT_SOURCE_DIR}/${t})
  endforeach()
  list(TRANSFORM serve_tests PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  add_test(NAME cli.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${ignored}
            ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME cli.serve
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${serve_tests})
  set_tests_properties(cli.pytest cli.serve PROPERTIES
    LABELS cli
    ENVIRONMENT "SOMOD=$<TARGET_FILE:somod>;SOMOD_SAMPLES=${SOMOD_SAMPLES_DIR};SOMOD_TESTS=${SOMOD_TESTS_DIR}")
endif()
