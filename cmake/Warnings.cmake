# One place for the warning flags every project target uses.
add_library(atmd_warnings INTERFACE)
target_compile_options(atmd_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null)
