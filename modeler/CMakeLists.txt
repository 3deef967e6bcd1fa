# somod-modeler: the Qt 5 editor. The editor is a library (somod_modeler) that tests drive
# without a window, plus a thin main.
find_package(Qt5 5.11 REQUIRED COMPONENTS Widgets OpenGL)
# Video export of runs (preview/video_export.cpp) through OpenCV's writer.
find_package(OpenCV REQUIRED COMPONENTS core videoio)

set(CMAKE_AUTOMOC ON)

file(GLOB SOMOD_MODELER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/document/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/commands/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/models/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/views/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/preview/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB SOMOD_MODELER_HEADERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/document/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/src/commands/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/src/models/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/src/views/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/src/preview/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h)

add_library(somod_modeler STATIC ${SOMOD_MODELER_SOURCES} ${SOMOD_MODELER_HEADERS})
add_library(somod::modeler ALIAS somod_modeler)
target_include_directories(somod_modeler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(somod_modeler PUBLIC somod::runtime Qt5::Widgets Qt5::OpenGL)
target_link_libraries(somod_modeler PRIVATE opencv_core opencv_videoio)
target_compile_definitions(somod_modeler PRIVATE
  SOMOD_SOURCE_RESOURCE_DIR="${SOMOD_RESOURCE_DIR}"
  SOMOD_INSTALL_RESOURCE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/somod"
  SOMOD_VERSION="${PROJECT_VERSION}")
somod_warnings(somod_modeler)

add_executable(somod-modeler app/main.cpp)
target_link_libraries(somod-modeler PRIVATE somod::modeler)
somod_warnings(somod-modeler)
install(TARGETS somod-modeler RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
