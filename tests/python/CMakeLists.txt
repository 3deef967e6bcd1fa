# The somod Python package driven by pytest (Debian's python3-pytest), against the build
# tree's package; tests/consumer runs the same suite against an installed one.
add_test(NAME python.pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES
  LABELS python
  ENVIRONMENT "SOMOD=$<TARGET_FILE:somod>;PYTHONPATH=${SOMOD_PYTHON_BUILD_DIR};SOMOD_PYTHON_DIR=${SOMOD_PYTHON_BUILD_DIR};SOMOD_SAMPLES=${SOMOD_SAMPLES_DIR}")
