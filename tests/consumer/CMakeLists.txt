# A downstream project that uses an installed somod the way other programs do:
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX -DSOMOD_SAMPLES=samples
# run_consumer.py installs the build into a temporary prefix and drives this.
cmake_minimum_required(VERSION 3.16)
project(somod_consumer LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(SOMOD_SAMPLES "" CACHE PATH "The samples folder of a somod source tree")
set(SOMOD_EXPECTED_PREFIX "" CACHE PATH "The prefix somod must be found in (checked)")

find_package(somod 0.1 REQUIRED COMPONENTS formats runtime c)
message(STATUS "somod ${somod_VERSION} from ${somod_DIR}; resources in ${somod_RESOURCE_DIR}")

# Formats alone: Eigen and nlohmann_json come with it, nothing of the runtime.
add_executable(consumer_formats consumer_formats.cpp)
target_link_libraries(consumer_formats PRIVATE somod::formats)

# The runtime: compile a world and step it.
add_executable(consumer_runtime consumer_runtime.cpp)
target_link_libraries(consumer_runtime PRIVATE somod::runtime)

# The C API from C.
add_executable(consumer_c consumer_c.c)
set_target_properties(consumer_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(consumer_c PRIVATE somod::c)

enable_testing()
add_test(NAME consumer_formats COMMAND consumer_formats ${SOMOD_SAMPLES})
add_test(NAME consumer_runtime COMMAND consumer_runtime ${SOMOD_SAMPLES} ${SOMOD_EXPECTED_PREFIX})
add_test(NAME consumer_c COMMAND consumer_c ${SOMOD_SAMPLES})
