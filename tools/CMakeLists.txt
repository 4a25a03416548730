# Developer tools built with the project (ORIENT_BUILD_TOOLS). Script-only tools (perf/, kernels/)
# need no build rules.
add_subdirectory(accuracy)
