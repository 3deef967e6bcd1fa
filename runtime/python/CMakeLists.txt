# The somod Python package: pure-Python definitions and wrappers (somod/*.py, type stubs)
# over the pybind11 extension _somod (src/). Built into ${CMAKE_BINARY_DIR}/python/somod so
# that PYTHONPATH=build/python imports the build tree; installed into
# SOMOD_PYTHON_INSTALL_DIR/somod.
if(NOT DEFINED Python_EXECUTABLE AND DEFINED Python3_EXECUTABLE)
  set(Python_EXECUTABLE ${Python3_EXECUTABLE})
endif()
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(SOMOD_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
  "Where the somod Python package goes, relative to the prefix (add it to PYTHONPATH)")
set(SOMOD_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(package_dir ${CMAKE_BINARY_DIR}/python/somod)

pybind11_add_module(somod_python MODULE
  src/bind_formats.cpp
  src/bind_runtime.cpp
  src/bind_service.cpp
  src/convert_behaviour.cpp
  src/convert_object.cpp
  src/convert_values.cpp
  src/convert_world.cpp
  src/module.cpp
  src/state_to_py.cpp
)
target_link_libraries(somod_python PRIVATE somod::runtime)
if(NOT SOMOD_SHARED)  # static libraries linked into the extension must be position independent
  set_target_properties(somod_formats somod_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
target_compile_definitions(somod_python PRIVATE SOMOD_VERSION="${PROJECT_VERSION}")
set_target_properties(somod_python PROPERTIES
  OUTPUT_NAME _somod
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
somod_warnings(somod_python)

set(python_files
  somod/__init__.py somod/behaviours.py somod/diagnostics.py somod/io.py somod/objects.py
  somod/runtime.py somod/service.py somod/state.py somod/worlds.py somod/_somod.pyi somod/py.typed)
set(copies)
foreach(file ${python_files})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${file}
            ${CMAKE_BINARY_DIR}/python/${file}
    DEPENDS ${file})
  list(APPEND copies ${CMAKE_BINARY_DIR}/python/${file})
endforeach()
add_custom_target(somod_python_files ALL DEPENDS ${copies})
add_dependencies(somod_python somod_python_files)

if(SOMOD_SHARED)
  file(RELATIVE_PATH up /${SOMOD_PYTHON_INSTALL_DIR}/somod /${CMAKE_INSTALL_LIBDIR})
  set_target_properties(somod_python PROPERTIES INSTALL_RPATH "\$ORIGIN/${up}")
endif()
install(TARGETS somod_python LIBRARY DESTINATION ${SOMOD_PYTHON_INSTALL_DIR}/somod)
message(STATUS "somod Python package: built into ${CMAKE_BINARY_DIR}/python, installs into "
               "PREFIX/${SOMOD_PYTHON_INSTALL_DIR} (SOMOD_PYTHON_INSTALL_DIR)")
list(TRANSFORM python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
install(FILES ${python_files} DESTINATION ${SOMOD_PYTHON_INSTALL_DIR}/somod)
