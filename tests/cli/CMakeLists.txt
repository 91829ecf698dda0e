airmotor_add_test(test_cli_excite SOURCES test_cli_excite.cpp LIBS airmotor_io LABEL cli)
target_compile_definitions(test_cli_excite PRIVATE AIRMOTOR_CLI="$<TARGET_FILE:airmotor>")
add_dependencies(test_cli_excite airmotor)
