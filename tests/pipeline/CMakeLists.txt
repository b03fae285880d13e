# The asset pipeline: readers, bad inputs, conversion to the core and back, LOD chains, writers.
# The Khronos-validator checks of the CLI's outputs are node tests (*.test.mjs here, run by tools/test.sh).
lodkit_add_test(pipeline_tests
  SOURCES text_reader_test.cpp gltf_reader_test.cpp bad_input_test.cpp lod_chain_test.cpp writer_test.cpp
    image_output_test.cpp
  LIBS lodkit_pipeline)
target_include_directories(pipeline_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The filter tests compare pipeline/src/meshopt_filters.h with libmeshoptimizer's own decoders.
lodkit_add_test(meshopt_filter_tests SOURCES meshopt_filters_test.cpp LIBS lodkit_pipeline ${LODKIT_MESHOPTIMIZER_LIBRARY})
target_include_directories(meshopt_filter_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/pipeline/src)
target_compile_definitions(meshopt_filter_tests PRIVATE JSON_NOEXCEPTION)
# The writer tests decode outputs with the pipeline's own checked reader (pipeline/src/gltf_source.h),
# which is compiled with JSON_NOEXCEPTION: the tests must see nlohmann the same way.
target_include_directories(pipeline_tests PRIVATE ${CMAKE_SOURCE_DIR}/pipeline/src)
target_compile_definitions(pipeline_tests PRIVATE JSON_NOEXCEPTION)
