# Installing somod: headers under include/somod/, the shared libraries (SONAME-versioned),
# the command-line tools, resources under share/somod, the CMake package `somod` (targets
# somod::formats, somod::runtime, somod::c) and pkg-config files. Included by the top-level
# CMakeLists after every subdirectory, so it sees every target the build has.
#
#   cmake --install build --prefix P     then find_package(somod) with P in CMAKE_PREFIX_PATH,
#                                        or pkg-config with P/lib/pkgconfig in PKG_CONFIG_PATH
include(CMakePackageConfigHelpers)

set(SOMOD_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/somod CACHE STRING
  "Where the CMake package files go, relative to the prefix")
set(SOMOD_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig CACHE STRING
  "Where the pkg-config files go, relative to the prefix")

# Installed binaries find the libraries of their own prefix, wherever the prefix is put.
function(somod_install_rpath target destination)
  if(SOMOD_SHARED)
    file(RELATIVE_PATH up /${destination} /${CMAKE_INSTALL_LIBDIR})
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "\$ORIGIN/${up}")
  endif()
endfunction()

set(somod_components formats)
set_target_properties(somod_formats PROPERTIES EXPORT_NAME formats)
somod_install_rpath(somod_formats ${CMAKE_INSTALL_LIBDIR})
if(TARGET somod_runtime)
  list(APPEND somod_components runtime)
  set_target_properties(somod_runtime PROPERTIES EXPORT_NAME runtime)
  somod_install_rpath(somod_runtime ${CMAKE_INSTALL_LIBDIR})
endif()
if(TARGET somod_c)
  somod_install_rpath(somod_c ${CMAKE_INSTALL_LIBDIR})
endif()
foreach(tool somod somod-modeler)
  if(TARGET ${tool})
    somod_install_rpath(${tool} ${CMAKE_INSTALL_BINDIR})  # the tools install themselves
  endif()
endforeach()

list(TRANSFORM somod_components PREPEND somod_ OUTPUT_VARIABLE somod_library_targets)
install(TARGETS ${somod_library_targets} EXPORT somodTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(component ${somod_components})
  install(DIRECTORY ${SOMOD_SOURCE_DIR}/${component}/include/somod/${component}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/somod)
  install(FILES ${PROJECT_BINARY_DIR}/${component}/include/somod/${component}/export.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/somod/${component})
endforeach()
install(DIRECTORY ${SOMOD_RESOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/somod)

# The C API (runtime/c) joins the same export set from its own CMakeLists.
if(TARGET somod_c)
  list(APPEND somod_components c)
endif()

# The CMake package.
set(SOMOD_PACKAGE_COMPONENTS ${somod_components})
if(TARGET somod_python)
  set(SOMOD_PACKAGE_HAS_PYTHON TRUE)
else()
  set(SOMOD_PACKAGE_HAS_PYTHON FALSE)
  set(SOMOD_PYTHON_INSTALL_DIR lib/python3/dist-packages)  # named in the config, not used
endif()
install(EXPORT somodTargets NAMESPACE somod:: FILE somodTargets.cmake
  DESTINATION ${SOMOD_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/somodConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/somodConfig.cmake
  INSTALL_DESTINATION ${SOMOD_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_DATADIR SOMOD_PYTHON_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/somodConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/somodConfig.cmake
  ${PROJECT_BINARY_DIR}/package/somodConfigVersion.cmake
  DESTINATION ${SOMOD_INSTALL_CMAKEDIR})

# pkg-config files, relocatable: the prefix is found from the .pc file's own folder.
file(RELATIVE_PATH SOMOD_PC_PREFIX /${SOMOD_INSTALL_PKGCONFIGDIR} /)
string(REGEX REPLACE "/$" "" SOMOD_PC_PREFIX "${SOMOD_PC_PREFIX}")
foreach(component formats runtime c)
  string(TOUPPER ${component} upper)
  if(SOMOD_SHARED)
    set(SOMOD_PC_${upper}_CFLAGS "")
  else()
    set(SOMOD_PC_${upper}_CFLAGS " -DSOMOD_${upper}_STATIC_DEFINE")
  endif()
endforeach()
set(CMAKE_DL_LIBS_FLAG "")
if(CMAKE_DL_LIBS)
  set(CMAKE_DL_LIBS_FLAG "-l${CMAKE_DL_LIBS}")
endif()
foreach(component ${somod_components})
  set(template ${SOMOD_SOURCE_DIR}/formats/cmake/somod-${component}.pc.in)
  if(NOT EXISTS ${template})
    set(template ${SOMOD_SOURCE_DIR}/runtime/cmake/somod-${component}.pc.in)
  endif()
  configure_file(${template} ${PROJECT_BINARY_DIR}/package/somod-${component}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/package/somod-${component}.pc
    DESTINATION ${SOMOD_INSTALL_PKGCONFIGDIR})
endforeach()
