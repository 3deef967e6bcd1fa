# The numbered examples: copy this folder to start a program that uses somod.
#
# On their own, against an installed somod:
#   cmake -S samples/examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-examples && ctest --test-dir build-examples
# In somod's own build they are built and run by ctest (labels "examples").
cmake_minimum_required(VERSION 3.16)
project(somod_examples LANGUAGES C CXX)

if(NOT TARGET somod::formats)  # on their own: find the installed package
  set(CMAKE_CXX_STANDARD 17)
  find_package(somod 0.1 REQUIRED COMPONENTS formats runtime c)
  find_package(Python3 COMPONENTS Interpreter)
  enable_testing()
  set(somod_examples_python_path ${somod_PYTHON_DIR})
else()  # inside somod's build: the build tree's Python package
  set(somod_examples_python_path ${SOMOD_PYTHON_BUILD_DIR})
endif()
set(samples ${CMAKE_CURRENT_SOURCE_DIR}/..)

add_executable(t01_load_object t01_load_object.cpp)
target_link_libraries(t01_load_object PRIVATE somod::formats)

add_executable(t02_validate t02_validate.c)
set_target_properties(t02_validate PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(t02_validate PRIVATE somod::c)

add_executable(t05_run_world t05_run_world.cpp)
target_link_libraries(t05_run_world PRIVATE somod::runtime)

if(COMMAND somod_warnings)
  somod_warnings(t01_load_object)
  somod_warnings(t05_run_world)
  target_compile_options(t02_validate PRIVATE -Wall -Wextra -Wpedantic -Werror)
endif()

file(GLOB sample_objects ${samples}/objects/*.smobj)
add_test(NAME examples.t01_load_object COMMAND t01_load_object ${samples}/objects/door.smobj)
add_test(NAME examples.t02_validate COMMAND t02_validate ${sample_objects})
add_test(NAME examples.t05_run_world COMMAND t05_run_world ${samples}/worlds/door.world.json)

if(Python3_Interpreter_FOUND AND somod_examples_python_path)
  add_test(NAME examples.t03_run_world
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/t03_run_world.py
            ${samples}/worlds/grasp.world.json)
  add_test(NAME examples.t04_edit_object
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/t04_edit_object.py
            ${samples}/objects/box.smobj ${CMAKE_CURRENT_BINARY_DIR}/wide_box.smobj)
  set_tests_properties(examples.t03_run_world examples.t04_edit_object PROPERTIES
    ENVIRONMENT "PYTHONPATH=${somod_examples_python_path}")
endif()
set_property(DIRECTORY APPEND PROPERTY LABELS examples)
