# Engine integration (issue 7): the C ABI (include/lodkit.h), built as liblodkit.so and liblodkit.a,
# installed with a CMake package and a pkg-config file. Both libraries carry the core inside them, so a
# consumer links one library and nothing of LODkit's C++ leaks out: the shared library exports only
# lodkit_* (version script), the static one needs libstdc++ and libm at link time.
if(EMSCRIPTEN OR NOT TARGET lodkit_pipeline)
  return()  # the browser reaches LODkit through wasm/, not through the C ABI
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The header's version must be the project's: lodkit_version() reports it and the package is named by it.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/lodkit.h version_lines REGEX "#define LODKIT_VERSION_(MAJOR|MINOR|PATCH) ")
string(REGEX REPLACE ".*MAJOR ([0-9]+).*MINOR ([0-9]+).*PATCH ([0-9]+).*" "\\1.\\2.\\3" header_version "${version_lines}")
if(NOT header_version VERSION_EQUAL PROJECT_VERSION)
  message(FATAL_ERROR "lodkit.h says ${header_version} but the project is ${PROJECT_VERSION}")
endif()

file(GLOB LODKIT_CAPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lodkit_capi_objects OBJECT ${LODKIT_CAPI_SOURCES})
target_include_directories(lodkit_capi_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(lodkit_capi_objects PRIVATE
  $<TARGET_PROPERTY:lodkit_core,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:lodkit_pipeline,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(lodkit_capi_objects PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra)
set_target_properties(lodkit_capi_objects PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)

# lodkit_asset_load reads files through the pipeline, which decodes EXT_meshopt_compression with its
# private copy of meshoptimizer (lodkit_private_meshoptimizer, cmake/Dependencies.cmake) — inside both
# libraries, under names no host's meshoptimizer shares — or, without the source, Debian's library.
set(lodkit_objects $<TARGET_OBJECTS:lodkit_capi_objects> $<TARGET_OBJECTS:lodkit_core> $<TARGET_OBJECTS:lodkit_pipeline>)

add_library(lodkit_shared SHARED ${lodkit_objects})
set_target_properties(lodkit_shared PROPERTIES
  OUTPUT_NAME lodkit VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME lodkit LINKER_LANGUAGE CXX)
target_include_directories(lodkit_shared PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_options(lodkit_shared PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/lodkit.map -Wl,--no-undefined)
set_property(TARGET lodkit_shared APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/lodkit.map)
target_link_libraries(lodkit_shared PRIVATE m)

add_library(lodkit_static STATIC ${lodkit_objects})
set_target_properties(lodkit_static PROPERTIES OUTPUT_NAME lodkit EXPORT_NAME lodkit_static LINKER_LANGUAGE CXX)
target_include_directories(lodkit_static PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# A C program linking the archive needs the C++ runtime the core uses (and, without the private copy,
# Debian's meshoptimizer).
set(LODKIT_PC_MESHOPTIMIZER "")
if(NOT LODKIT_PRIVATE_MESHOPTIMIZER)
  target_link_libraries(lodkit_shared PRIVATE ${LODKIT_MESHOPTIMIZER_LIBRARY})
  target_link_libraries(lodkit_static INTERFACE meshoptimizer)
  set(LODKIT_PC_MESHOPTIMIZER "-lmeshoptimizer ")
endif()
target_link_libraries(lodkit_static INTERFACE stdc++ m)

add_subdirectory(meshopt)

add_library(lodkit::lodkit ALIAS lodkit_shared)
add_library(lodkit::lodkit_static ALIAS lodkit_static)

# ---- install: cmake --install <build> [--component lodkit] --prefix <prefix>
install(FILES include/lodkit.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT lodkit)
install(TARGETS lodkit_shared lodkit_static EXPORT lodkitTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT lodkit
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT lodkit
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT lodkit
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(lodkit_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/lodkit)
install(EXPORT lodkitTargets NAMESPACE lodkit:: DESTINATION ${lodkit_package_dir} COMPONENT lodkit)
configure_package_config_file(cmake/lodkitConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/lodkitConfig.cmake
  INSTALL_DESTINATION ${lodkit_package_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lodkitConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lodkitConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/lodkitConfigVersion.cmake
  DESTINATION ${lodkit_package_dir} COMPONENT lodkit)
# The .pc files name the prefix given at install time (cmake --install --prefix), not the configure-time
# one. lodkit.pc links the shared library; lodkit-static.pc names liblodkit.a as a file (-l:liblodkit.a),
# because `pkg-config --static` only adds Libs.private and the linker would still take the .so beside it.
install(CODE "
  set(CMAKE_INSTALL_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
  set(CMAKE_INSTALL_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
  set(PROJECT_VERSION \"${PROJECT_VERSION}\")
  set(LODKIT_PC_MESHOPTIMIZER \"${LODKIT_PC_MESHOPTIMIZER}\")
  foreach(name lodkit lodkit-static)
    configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/cmake/\${name}.pc.in\"
                   \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig/\${name}.pc\" @ONLY)
  endforeach()
  " COMPONENT lodkit)
# The build-step command (engine_integration/cli) goes with the package.
if(TARGET lodkit)
  install(TARGETS lodkit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT lodkit)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
