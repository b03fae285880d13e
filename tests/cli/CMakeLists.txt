# The CLI's stages below the command line (engine_integration/cli): planning outputs from folders,
# depfile text, content hashes and build records. The command end to end: tests/pipeline/*.test.mjs.
if(TARGET lodkit_cli_stages)
  lodkit_add_test(cli_tests SOURCES build_plan_test.cpp build_record_test.cpp LIBS lodkit_cli_stages)
endif()
