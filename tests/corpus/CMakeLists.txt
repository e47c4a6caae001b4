# The hostile-input corpus (issue 13; docs/validation.md, "Hostile-input corpus"): corpus_check
# makes --count seeded mutants of the bundled cases and runs each through `vca` under a timeout.
# Label `corpus` (not `unit`): about two minutes on 2 shared cores at the default size (200 mutants). The size knob is
# the environment variable VCA_CORPUS_SIZE (e.g. VCA_CORPUS_SIZE=3000 ctest -L corpus).
add_executable(corpus_check corpus_check.cpp)
vca_set_warnings(corpus_check)
target_link_libraries(corpus_check PRIVATE Threads::Threads)
add_dependencies(corpus_check vca)
add_test(NAME corpus.hostile_inputs
         COMMAND corpus_check --vca $<TARGET_FILE:vca> --cases ${PROJECT_SOURCE_DIR}/cases
                 --work ${CMAKE_CURRENT_BINARY_DIR}/work --count 200 --seed 13 --jobs 2 --timeout 60)
set_tests_properties(corpus.hostile_inputs PROPERTIES LABELS corpus TIMEOUT 600 PROCESSORS 2 RUN_SERIAL TRUE)
