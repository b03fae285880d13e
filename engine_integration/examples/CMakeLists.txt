# The samples of issue 7: an engine's import hook written in C against lodkit.h, and an engine that
# swaps its meshoptimizer function pointer for LODkit's drop-in.
add_executable(lodkit_import_hook import_hook.c)
set_target_properties(lodkit_import_hook PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(lodkit_import_hook PRIVATE -Wall -Wextra)
target_link_libraries(lodkit_import_hook PRIVATE lodkit_shared)

add_executable(lodkit_swap_meshopt swap_meshopt.c)
set_target_properties(lodkit_swap_meshopt PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(lodkit_swap_meshopt PRIVATE -Wall -Wextra)
target_link_libraries(lodkit_swap_meshopt PRIVATE lodkit_shared ${LODKIT_MESHOPTIMIZER_LIBRARY})
