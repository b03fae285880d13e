# lodkit_pipeline: asset readers and writers (glTF/GLB, OBJ, OFF), conversion to and from the core's
# wedge mesh, LOD chains, meshoptimizer post-passes. Exceptions stay off: nlohmann::json is used with
# JSON_NOEXCEPTION and its non-throwing entry points only. Built natively and with em++.
file(GLOB LODKIT_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM LODKIT_PIPELINE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/option_table.cpp)

# lodkit_options: the option table (lodkit/option_table.h), a library of its own because the WASM
# module's simplify call parses its options with it even when the module is built without the pipeline.
add_library(lodkit_options STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/option_table.cpp)
target_include_directories(lodkit_options PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_options(lodkit_options PRIVATE -fno-exceptions -Wall -Wextra)
target_compile_definitions(lodkit_options PRIVATE JSON_NOEXCEPTION)
target_link_libraries(lodkit_options PUBLIC lodkit_core)
if(EMSCRIPTEN)
  target_include_directories(lodkit_options SYSTEM PRIVATE ${LODKIT_THIRD_PARTY})
endif()

add_library(lodkit_pipeline STATIC ${LODKIT_PIPELINE_SOURCES})
target_include_directories(lodkit_pipeline PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(lodkit_pipeline PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(lodkit_pipeline PRIVATE -fno-exceptions -Wall -Wextra)
target_compile_definitions(lodkit_pipeline PRIVATE JSON_NOEXCEPTION)
target_link_libraries(lodkit_pipeline PUBLIC lodkit_core lodkit_options)

# meshoptimizer (vertex cache and fetch order, EXT_meshopt_compression) as a private copy, natively and
# under em++ (cmake/Dependencies.cmake). Without its source: natively Debian's shared library, whose
# meshopt_* symbols a host program's meshoptimizer can interpose (said at configure time); under em++
# nothing, and wasm/ builds the module without the pipeline.
lodkit_private_meshoptimizer(lodkit_pipeline)
if(EMSCRIPTEN)
  # nlohmann is header-only and comes through LODKIT_THIRD_PARTY (cmake/Dependencies.cmake).
  target_include_directories(lodkit_pipeline SYSTEM PRIVATE ${LODKIT_THIRD_PARTY})
else()
  if(NOT LODKIT_PRIVATE_MESHOPTIMIZER)
    message(WARNING "no meshoptimizer source: the pipeline links Debian's libmeshoptimizer, which a host "
                    "program's own meshoptimizer can interpose in liblodkit.so")
    target_link_libraries(lodkit_pipeline PUBLIC ${LODKIT_MESHOPTIMIZER_LIBRARY})
  endif()

  # The CLI's stages are a library of their own, so tests/cli can check planning, depfiles and records.
  set(LODKIT_CLI_DIR ${CMAKE_SOURCE_DIR}/engine_integration/cli)
  add_library(lodkit_cli_stages STATIC
    ${LODKIT_CLI_DIR}/arguments.cpp ${LODKIT_CLI_DIR}/build_plan.cpp ${LODKIT_CLI_DIR}/build_record.cpp
    ${LODKIT_CLI_DIR}/build_step.cpp ${LODKIT_CLI_DIR}/inspect_commands.cpp ${LODKIT_CLI_DIR}/progress_display.cpp)
  target_include_directories(lodkit_cli_stages PUBLIC ${LODKIT_CLI_DIR})
  find_library(LODKIT_XXHASH_LIBRARY xxhash REQUIRED)  # Debian's libxxhash-dev: the build records' hash
  target_link_libraries(lodkit_cli_stages PUBLIC lodkit_pipeline PRIVATE ${LODKIT_XXHASH_LIBRARY})
  target_compile_options(lodkit_cli_stages PRIVATE -fno-exceptions -Wall -Wextra)
  add_executable(lodkit ${LODKIT_CLI_DIR}/main.cpp)
  target_link_libraries(lodkit PRIVATE lodkit_cli_stages)
  target_compile_options(lodkit PRIVATE -fno-exceptions -Wall -Wextra)
  set_target_properties(lodkit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
