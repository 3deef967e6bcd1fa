# somod::runtime — the headless runtime (geometry, world model and state, agents,
# perception, reasoning, missions) — and the somod command line.
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc ml)
find_package(embree 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)  # standalone Asio, header-only (libasio-dev)

add_library(somod_runtime ${SOMOD_LIBRARY_TYPE}
  src/agent/arm.cpp
  src/agent/gaze.cpp
  src/agent/hands.cpp
  src/agent/planner.cpp
  src/agent/walk.cpp
  src/geometry/import.cpp
  src/geometry/mesh.cpp
  src/geometry/primitives.cpp
  src/io/look_picture.cpp
  src/io/png.cpp
  src/io/top_view.cpp
  src/io/trace.cpp
  src/mission/mission_runner.cpp
  src/model/compile_agent.cpp
  src/model/compile_checks.cpp
  src/model/compile_object.cpp
  src/model/compile_world.cpp
  src/model/resources.cpp
  src/perception/attention.cpp
  src/perception/classifiers/knn.cpp
  src/perception/classifiers/mlp.cpp
  src/perception/classifiers/model.cpp
  src/perception/classifiers/som.cpp
  src/perception/face_cues.cpp
  src/perception/features.cpp
  src/perception/glimpse_features.cpp
  src/perception/silhouette_cues.cpp
  src/perception/strip_features.cpp
  src/perception/foveal.cpp
  src/perception/foveal_stereo.cpp
  src/perception/percept_memory.cpp
  src/perception/oracle.cpp
  src/perception/perceivers.cpp
  src/perception/retina_perceiver.cpp
  src/perception/retina_render.cpp
  src/perception/shading.cpp
  src/perception/specks.cpp
  src/perception/stereo.cpp
  src/perception/training.cpp
  src/perception/training_run.cpp
  src/reasoning/interpreter.cpp
  src/reasoning/queries.cpp
  src/run/run.cpp
  src/service/client.cpp
  src/service/connection.cpp
  src/service/protocol.cpp
  src/service/remote_perceiver.cpp
  src/service/server.cpp
  src/service/session.cpp
  src/service/session_query.cpp
  src/service/worlds.cpp
  src/random.cpp
  src/state/near.cpp
  src/state/state.cpp
  src/step.cpp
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
target_link_libraries(somod_runtime PUBLIC somod::formats
  PRIVATE assimp::assimp opencv_core opencv_imgproc opencv_ml embree PNG::PNG OpenMP::OpenMP_CXX)
target_compile_definitions(somod_runtime PRIVATE
  SOMOD_SOURCE_RESOURCE_DIR="${SOMOD_RESOURCE_DIR}"
  SOMOD_INSTALL_RESOURCE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/somod")
set_target_properties(somod_runtime PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
if(NOT SOMOD_SHARED)
  target_compile_definitions(somod_runtime PUBLIC SOMOD_RUNTIME_STATIC_DEFINE)
endif()
somod_warnings(somod_runtime)
target_link_libraries(somod_runtime PRIVATE ${CMAKE_DL_LIBS})  # dladdr, for resourceDir()
# The perception service (src/service): Asio stays private, out of the public headers.
target_include_directories(somod_runtime SYSTEM PRIVATE ${ASIO_INCLUDE_DIR})
target_compile_definitions(somod_runtime PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED
  SOMOD_RUNTIME_VERSION="${PROJECT_VERSION}")
target_link_libraries(somod_runtime PRIVATE Threads::Threads)

add_executable(somod
  src/cli/main.cpp
  src/cli/cli_common.cpp
  src/cli/validate.cpp
  src/cli/print.cpp
  src/cli/fmt.cpp
  src/cli/run.cpp
  src/cli/perceive.cpp
  src/cli/train.cpp
  src/cli/serve.cpp
)
target_link_libraries(somod PRIVATE somod::runtime CLI11::CLI11)
target_compile_definitions(somod PRIVATE SOMOD_VERSION="${PROJECT_VERSION}")
somod_warnings(somod)
install(TARGETS somod RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
