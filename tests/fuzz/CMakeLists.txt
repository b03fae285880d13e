# Fuzz targets (libFuzzer's LLVMFuzzerTestOneInput). Every build replays their committed corpora
# (tests/fuzz/corpus/<target>, small inputs libFuzzer found) through replay_main.cpp as CTest tests — in
# the Release and the sanitizer builds alike. With -DLODKIT_LIBFUZZER=ON (clang; tools/fuzz.sh) they are
# linked with libFuzzer instead, to search for new inputs.
option(LODKIT_LIBFUZZER "Link the fuzz targets with libFuzzer (clang) instead of the corpus replayer" OFF)

function(lodkit_add_fuzz_target name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  if(LODKIT_LIBFUZZER)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    add_test(NAME ${name}_corpus COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endfunction()

lodkit_add_fuzz_target(fuzz_simplify lodkit_core)
lodkit_add_fuzz_target(fuzz_read_asset lodkit_pipeline)
lodkit_add_fuzz_target(fuzz_meshopt_filters lodkit_pipeline)
target_include_directories(fuzz_meshopt_filters PRIVATE ${CMAKE_SOURCE_DIR}/pipeline/src)
lodkit_add_fuzz_target(fuzz_capi lodkit_static)
lodkit_add_fuzz_target(fuzz_meshopt lodkit_meshopt_static)
target_include_directories(fuzz_capi PRIVATE ${CMAKE_SOURCE_DIR}/engine_integration/include)
