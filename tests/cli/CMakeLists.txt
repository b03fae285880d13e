# The CLI's stages below the command line (engine_integration/cli): planning outputs from folders,
# depfile text, content hashes and build records, and the option table. The command end to end:
# tests/pipeline/*.test.mjs.
if(TARGET lodkit_cli_stages)
  lodkit_add_test(cli_tests SOURCES build_plan_test.cpp build_record_test.cpp LIBS lodkit_cli_stages)
  # The option table through both front ends: the CLI's parser and the WASM module's JSON parser
  # (wasm/src/options_json.cpp, compiled natively here as the module's reference helper does).
  lodkit_add_test(cli_option_table_tests
    SOURCES option_table_test.cpp ${CMAKE_SOURCE_DIR}/wasm/src/options_json.cpp LIBS lodkit_cli_stages)
  target_include_directories(cli_option_table_tests PRIVATE ${CMAKE_SOURCE_DIR}/wasm/src)
  target_compile_definitions(cli_option_table_tests PRIVATE JSON_NOEXCEPTION)
endif()
