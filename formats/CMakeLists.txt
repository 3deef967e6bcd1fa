# somod::formats — the Qt-free definition library: object, world and mission files, the
# behaviour language, the validator. Depends on Eigen and nlohmann_json only.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

add_library(somod_formats ${SOMOD_LIBRARY_TYPE}
  src/behaviour.cpp
  src/body.cpp
  src/behaviour_json.cpp
  src/behaviour_parser.cpp
  src/behaviour_printer.cpp
  src/canonical_json.cpp
  src/common.cpp
  src/diagnostics.cpp
  src/field_reader.cpp
  src/file_io.cpp
  src/json_positions.cpp
  src/json_text.cpp
  src/migrate.cpp
  src/mission_text.cpp
  src/object.cpp
  src/object_reader.cpp
  src/object_writer.cpp
  src/postures.cpp
  src/suggest.cpp
  src/text_lexer.cpp
  src/validator.cpp
  src/validator_behaviours.cpp
  src/world_io.cpp
  src/writer_common.cpp
)
add_library(somod::formats ALIAS somod_formats)
generate_export_header(somod_formats
  BASE_NAME SOMOD_FORMATS
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/somod/formats/export.h)
target_include_directories(somod_formats
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_link_libraries(somod_formats PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
set_target_properties(somod_formats PROPERTIES
  OUTPUT_NAME somod_formats
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
if(NOT SOMOD_SHARED)
  target_compile_definitions(somod_formats PUBLIC SOMOD_FORMATS_STATIC_DEFINE)
endif()
somod_warnings(somod_formats)
