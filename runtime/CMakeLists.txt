# somod::runtime and the somod command line.
find_package(CLI11 REQUIRED)

add_executable(somod
  src/cli/main.cpp
  src/cli/cli_common.cpp
  src/cli/validate.cpp
  src/cli/print.cpp
  src/cli/fmt.cpp
)
target_link_libraries(somod PRIVATE somod::formats CLI11::CLI11)
target_compile_definitions(somod PRIVATE
  SOMOD_SOURCE_RESOURCE_DIR="${SOMOD_RESOURCE_DIR}"
  SOMOD_INSTALL_RESOURCE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/somod"
  SOMOD_VERSION="${PROJECT_VERSION}")
somod_warnings(somod)
install(TARGETS somod RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
