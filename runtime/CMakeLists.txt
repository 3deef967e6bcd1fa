# somod::runtime — the headless runtime (geometry, world model and state, agents,
# perception, reasoning, missions) — and the somod command line.
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)

add_library(somod_runtime ${SOMOD_LIBRARY_TYPE}
  src/geometry/import.cpp
  src/geometry/mesh.cpp
  src/geometry/primitives.cpp
)
add_library(somod::runtime ALIAS somod_runtime)
generate_export_header(somod_runtime
  BASE_NAME SOMOD_RUNTIME
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/somod/runtime/export.h)
target_include_directories(somod_runtime
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_link_libraries(somod_runtime PUBLIC somod::formats PRIVATE assimp::assimp)
set_target_properties(somod_runtime PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
if(NOT SOMOD_SHARED)
  target_compile_definitions(somod_runtime PUBLIC SOMOD_RUNTIME_STATIC_DEFINE)
endif()
somod_warnings(somod_runtime)

add_executable(somod
  src/cli/main.cpp
  src/cli/cli_common.cpp
  src/cli/validate.cpp
  src/cli/print.cpp
  src/cli/fmt.cpp
)
target_link_libraries(somod PRIVATE somod::runtime CLI11::CLI11)
target_compile_definitions(somod PRIVATE
  SOMOD_SOURCE_RESOURCE_DIR="${SOMOD_RESOURCE_DIR}"
  SOMOD_INSTALL_RESOURCE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/somod"
  SOMOD_VERSION="${PROJECT_VERSION}")
somod_warnings(somod)
install(TARGETS somod RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
