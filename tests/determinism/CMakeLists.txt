# Determinism (docs/testing.md): the same configuration and seeds give byte-identical outputs,
# run after run and whatever the number of sweep workers.
stereovp_add_test(test_determinism SOURCES test_determinism.cpp LIBS nlohmann_json::nlohmann_json
  LABELS determinism cli TIMEOUT 600)
add_dependencies(test_determinism stereovp)
