# somod::c — the stable C interface (include/somod/somod_c.h) over somod::formats and the
# essentials of somod::runtime. It is its own library so that the C ABI is versioned on its
# own (SOVERSION = SOMOD_C_API major) and so that C++ users never pay for it; it lives
# under runtime/ because runs need the runtime, and one library keeps one header and one
# error convention for C users.
add_library(somod_c ${SOMOD_LIBRARY_TYPE}
  src/diagnostics.cpp
  src/errors.cpp
  src/object.cpp
  src/object_features.cpp
  src/object_infos.cpp
  src/run.cpp
  src/run_state.cpp
  src/world.cpp
)
add_library(somod::c ALIAS somod_c)
generate_export_header(somod_c
  BASE_NAME SOMOD_C
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/somod/c_export.h)
target_include_directories(somod_c
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
# The C header needs nothing of C++; the C++ libraries are an implementation detail.
target_link_libraries(somod_c PRIVATE somod::runtime)
target_compile_definitions(somod_c PRIVATE SOMOD_VERSION="${PROJECT_VERSION}")
# The C ABI has its own version: SOVERSION changes only when the C interface breaks.
set_target_properties(somod_c PROPERTIES
  EXPORT_NAME c
  VERSION 1.0.0
  SOVERSION 1)
if(NOT SOMOD_SHARED)
  target_compile_definitions(somod_c PUBLIC SOMOD_C_STATIC_DEFINE)
endif()
somod_warnings(somod_c)

install(TARGETS somod_c EXPORT somodTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/somod/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/somod)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/somod/c_export.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/somod)
