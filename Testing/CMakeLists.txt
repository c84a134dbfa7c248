# Tests that are not per-module: pvpython pipelines, corpus, MPI, GUI, fuzzing, sanitizers.
# (The C++ tests of each module are in its own Testing folder.)
# The fuzzer's regression inputs through the read path (and, with clang, the fuzz target itself).
add_subdirectory(Fuzz)

# The meshing core's C++ tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
add_subdirectory(Sanitizers)

add_subdirectory(Python)
