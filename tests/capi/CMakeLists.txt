# The C ABI's tests (issue 7): the ABI from C, misuse, drop-in parity with meshoptimizer on the shared
# meshes, the exported symbols of liblodkit.so, the samples, and an external CMake project built
# against a `cmake --install` of the package.
if(NOT TARGET lodkit_shared)
  return()
endif()

# Compiled as C (C99), not C++.
add_executable(capi_abi_c abi_test.c)
set_target_properties(capi_abi_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(capi_abi_c PRIVATE -Wall -Wextra -pedantic)
target_compile_definitions(capi_abi_c PRIVATE LODKIT_SHARED_DATA="${LODKIT_SHARED_DATA}")
target_link_libraries(capi_abi_c PRIVATE lodkit_shared m)
add_test(NAME capi_abi_c COMMAND capi_abi_c)

lodkit_add_test(capi_misuse SOURCES misuse_test.cpp LIBS lodkit_shared)
lodkit_add_test(capi_asset_mesh SOURCES asset_mesh_test.cpp LIBS lodkit_shared)
target_include_directories(capi_asset_mesh PRIVATE ${CMAKE_SOURCE_DIR}/tests/pipeline)

# Parity with Debian's meshoptimizer 0.18: the test asserts, the figures program prints.
add_library(capi_parity_support STATIC parity_support.cpp)
target_link_libraries(capi_parity_support PUBLIC lodkit_shared lodkit_pipeline ${LODKIT_MESHOPTIMIZER_LIBRARY})
lodkit_add_test(capi_drop_in_parity SOURCES drop_in_parity_test.cpp LIBS capi_parity_support)
add_executable(capi_drop_in_figures drop_in_figures.cpp)
target_link_libraries(capi_drop_in_figures PRIVATE capi_parity_support)
# Run by drop_in_attributes.test.mjs (node's test runner) to compare with npm meshoptimizer 1.x.
add_executable(capi_drop_in_tool drop_in_tool.cpp)
target_link_libraries(capi_drop_in_tool PRIVATE capi_parity_support)

# One meshoptimizer per process: a host with its own meshopt_* (traps) against both libraries.
foreach(kind shared static)
  add_executable(capi_host_meshopt_${kind} host_meshopt.c)
  set_target_properties(capi_host_meshopt_${kind} PROPERTIES C_STANDARD 99 ENABLE_EXPORTS ON)
  target_link_libraries(capi_host_meshopt_${kind} PRIVATE lodkit_${kind})
  add_test(NAME capi_host_meshopt_${kind}
    COMMAND capi_host_meshopt_${kind} ${LODKIT_SHARED_DATA}/gltf/pirate-meshopt-compressed.glb)
endforeach()

add_test(NAME capi_exported_symbols
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_exported_symbols.sh $<TARGET_FILE:lodkit_shared>)

# Packaging: a plain C program against the installed library. Not in sanitized builds, whose library
# would need the sanitizer runtimes on the consumer's link line too; the Release build runs it.
if(NOT LODKIT_SANITIZE)
  add_test(NAME capi_install_consumer
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
            ${CMAKE_CURRENT_BINARY_DIR}/consumer_work ${CMAKE_C_COMPILER})
endif()

# The samples, on the shared data when it is there (exit code 77: skipped).
if(TARGET lodkit_import_hook)
  add_test(NAME capi_example_import_hook
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_if_present.sh ${LODKIT_SHARED_DATA}/gltf/2CylinderEngine.glb
            $<TARGET_FILE:lodkit_import_hook>)
  set_tests_properties(capi_example_import_hook PROPERTIES SKIP_RETURN_CODE 77)
endif()
if(TARGET lodkit_swap_meshopt)
  add_test(NAME capi_example_swap_meshopt
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_if_present.sh ${LODKIT_SHARED_DATA}/meshes/cow.off
            $<TARGET_FILE:lodkit_swap_meshopt>)
  set_tests_properties(capi_example_swap_meshopt PROPERTIES SKIP_RETURN_CODE 77)
endif()

find_package(Threads REQUIRED)
lodkit_add_test(capi_threads SOURCES threads_test.cpp LIBS lodkit_shared Threads::Threads)

# lodkit_meshopt (issue 18, item 1): its declarations against Debian's meshoptimizer.h (a compile-time
# check), and gltfpack 0.18 built twice from Debian's source — stock, and with src/simplifier.cpp left
# out and liblodkit_meshopt_0_18.a linked — for gltfpack_drop_in.test.mjs. Release builds only: the
# sanitized suites cover the drop-in through capi_drop_in_parity.
add_library(capi_meshopt_abi_check OBJECT meshopt_abi_check.cpp)
target_include_directories(capi_meshopt_abi_check PRIVATE ${CMAKE_SOURCE_DIR}/engine_integration/meshopt)
if(NOT LODKIT_SANITIZE)
  lodkit_meshoptimizer_source(meshopt_source)
  if(meshopt_source)
    file(GLOB meshopt_library_sources ${meshopt_source}/src/*.cpp)
    list(REMOVE_ITEM meshopt_library_sources ${meshopt_source}/src/simplifier.cpp)
    set(gltfpack_files animation basisenc basislib fileio gltfpack image json material mesh node parseobj
                       parsegltf stream write)
    list(TRANSFORM gltfpack_files PREPEND ${meshopt_source}/gltf/)
    list(TRANSFORM gltfpack_files APPEND .cpp)
    add_library(gltfpack_meshoptimizer_rest OBJECT ${meshopt_library_sources})
    add_library(gltfpack_objects OBJECT ${gltfpack_files} ${meshopt_source}/tools/meshloader.cpp)
    foreach(target gltfpack_meshoptimizer_rest gltfpack_objects)
      target_include_directories(${target} PRIVATE ${meshopt_source}/src)
      target_compile_options(${target} PRIVATE -w)  # third-party code, built as its CMake does
    endforeach()
    add_executable(gltfpack_stock $<TARGET_OBJECTS:gltfpack_objects> $<TARGET_OBJECTS:gltfpack_meshoptimizer_rest>
                                  ${meshopt_source}/src/simplifier.cpp)
    target_compile_options(gltfpack_stock PRIVATE -w)
    add_executable(gltfpack_lodkit $<TARGET_OBJECTS:gltfpack_objects> $<TARGET_OBJECTS:gltfpack_meshoptimizer_rest>)
    target_link_libraries(gltfpack_lodkit PRIVATE lodkit_meshopt_0_18)
    set_target_properties(gltfpack_stock gltfpack_lodkit PROPERTIES LINKER_LANGUAGE CXX
                          RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/gltfpack)
  else()
    message(WARNING "no meshoptimizer source: gltfpack is not built and its drop-in test skips")
  endif()
endif()
lodkit_add_test(capi_meshopt_api SOURCES meshopt_api_test.cpp LIBS lodkit_meshopt_static)
add_test(NAME capi_meshopt_exported_symbols
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_meshopt_symbols.sh $<TARGET_FILE:lodkit_meshopt_shared>)
