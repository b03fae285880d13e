# wasm/: the WebAssembly module behind the `lodkit` npm package (under Emscripten), and natively the
# reference helper the node tests compare it with (the same C layer, wasm/src, compiled by g++).

set(LODKIT_WASM_COMMON_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/options_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/simplify_exports.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/wasm_result.cpp)
set(LODKIT_WASM_EXPORTS
  _malloc _free _lodkitWasmInit _lodkitWasmSimplify _lodkitWasmOptionTable
  _lodkitWasmResultStatus _lodkitWasmResultMessage _lodkitWasmResultReport _lodkitWasmResultError
  _lodkitWasmResultIndices _lodkitWasmResultIndexCount _lodkitWasmResultPositions
  _lodkitWasmResultPositionCount _lodkitWasmResultAttributes _lodkitWasmResultAttributeCount
  _lodkitWasmResultSourceVertex _lodkitWasmResultSourceVertexCount _lodkitWasmResultBytes
  _lodkitWasmResultByteCount _lodkitWasmResultFree)

# -msimd128 (WebAssembly SIMD): measured against the scalar build in wasm/README.md ("SIMD"). It only
# reaches clang's auto-vectorizer and meshoptimizer's SIMD bitstream decoders (integer, same bytes):
# the core builds Eigen with EIGEN_DONT_VECTORIZE, and vectorized IEEE + - * / give the same bits as
# scalar ones under -ffp-contract=off, so the outputs stay equal to native.
option(LODKIT_WASM_SIMD "Build the WebAssembly module with -msimd128" OFF)
# Where the ES module goes. A second build (e.g. build/wasm-simd for the comparison) names its own
# folder so it does not replace the package's module.
set(LODKIT_WASM_DIST_DIR ${CMAKE_CURRENT_SOURCE_DIR}/dist CACHE PATH "Folder of the built lodkit_wasm.mjs")

# The error measure and the glTF pipeline are bound when their modules exist.
set(LODKIT_WASM_LIBS lodkit_core lodkit_options)
if(EXISTS ${CMAKE_SOURCE_DIR}/core/include/lodkit/measure.h)
  list(APPEND LODKIT_WASM_COMMON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/measure_exports.cpp)
  list(APPEND LODKIT_WASM_EXPORTS _lodkitWasmMeasure)
endif()

# Under em++ the pipeline needs meshoptimizer's sources, which Debian ships as a native library only:
# pipeline/ compiles Debian's source package of the native library's version as a private copy
# (cmake/Dependencies.cmake, lodkit_private_meshoptimizer), so WASM and native run the same meshoptimizer
# code. Without it (no deb-src index reachable) the module is built without generateLods.
set(LODKIT_WASM_PIPELINE OFF)
if(TARGET lodkit_pipeline AND (NOT EMSCRIPTEN OR LODKIT_PRIVATE_MESHOPTIMIZER))
  set(LODKIT_WASM_PIPELINE ON)
elseif(TARGET lodkit_pipeline)
  message(WARNING "wasm: no meshoptimizer source (fetch failed): the module is built without generateLods")
endif()
if(LODKIT_WASM_PIPELINE)
  list(APPEND LODKIT_WASM_COMMON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/lods_exports.cpp)
  list(APPEND LODKIT_WASM_EXPORTS _lodkitWasmGenerateLods)
  list(APPEND LODKIT_WASM_LIBS lodkit_pipeline)
endif()

function(lodkit_wasm_common target)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE ${LODKIT_WASM_LIBS} lodkit_eigen)
  target_compile_options(${target} PRIVATE -fno-exceptions -Wall -Wextra)
  # nlohmann::json without exceptions: every value is type-checked before it is read (options_json.cpp).
  target_compile_definitions(${target} PRIVATE JSON_NOEXCEPTION)
endfunction()

if(EMSCRIPTEN AND LODKIT_WASM_SIMD)
  foreach(target lodkit_core lodkit_pipeline)
    if(TARGET ${target})
      target_compile_options(${target} PRIVATE -msimd128)
    endif()
  endforeach()
endif()

if(EMSCRIPTEN)
  add_executable(lodkit_wasm ${LODKIT_WASM_COMMON_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/src/host_emscripten.cpp)
  lodkit_wasm_common(lodkit_wasm)
  if(LODKIT_WASM_SIMD)
    target_compile_options(lodkit_wasm PRIVATE -msimd128)
    target_link_options(lodkit_wasm PRIVATE -msimd128)
  endif()
  list(JOIN LODKIT_WASM_EXPORTS "," exports)
  # Memory: grows on demand up to 2 GB. 2 GB rather than 4 GB keeps every pointer below 2^31, so the JS
  # side can use them as plain (signed) numbers. The memory is imported, so a caller may pass a smaller
  # WebAssembly.Memory to cap it (LodkitWorker's maximumMemory option; the out-of-memory test uses it).
  # No exceptions: a failed allocation aborts the instance, which JS reports as a rejected promise.
  # SINGLE_FILE embeds the binary, so the module loads the same way in node, pages and module workers.
  # NODEJS_CATCH_*=0: a library must not install process-wide exception handlers.
  target_link_options(lodkit_wasm PRIVATE
    -sMODULARIZE=1 -sEXPORT_NAME=createLodkitModule -sSINGLE_FILE=1 -sENVIRONMENT=web,worker,node
    -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2GB -sIMPORTED_MEMORY=1 -sFILESYSTEM=0
    -sNODEJS_CATCH_EXIT=0 -sNODEJS_CATCH_REJECTION=0
    -sEXPORTED_FUNCTIONS=${exports}
    -sEXPORTED_RUNTIME_METHODS=UTF8ToString,stringToUTF8,lengthBytesUTF8)
  set_target_properties(lodkit_wasm PROPERTIES SUFFIX ".js")
  # The package and the web demo load wasm/dist/lodkit_wasm.mjs: the glue wrapped as an ES module.
  add_custom_command(TARGET lodkit_wasm POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DINPUT=$<TARGET_FILE:lodkit_wasm>
            -DOUTPUT=${LODKIT_WASM_DIST_DIR}/lodkit_wasm.mjs -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/make_esm.cmake
    COMMENT "wasm: writing ${LODKIT_WASM_DIST_DIR}/lodkit_wasm.mjs")
elseif(LODKIT_BUILD_TESTS)
  add_executable(lodkit_wasm_reference ${LODKIT_WASM_COMMON_SOURCES}
    ${CMAKE_CURRENT_SOURCE_DIR}/test/native/host_native.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test/native/reference_main.cpp)
  lodkit_wasm_common(lodkit_wasm_reference)
endif()
