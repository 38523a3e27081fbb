# proofs: the survey domain's generated SMT-LIB2 obligations and their CI gate. `auvplan_proofs --write
# proofs/` regenerates the committed files; the CTest test `proofs_gate` fails when the generated text differs
# from them (a domain change must come with its proofs) or when the z3 binary does not give the expected result.
add_executable(auvplan_proofs proofs_main.cpp)
auvplan_target_defaults(auvplan_proofs)
target_link_libraries(auvplan_proofs PRIVATE verify model)
if(Z3_EXECUTABLE)
  add_test(NAME proofs_gate COMMAND auvplan_proofs --check ${CMAKE_CURRENT_SOURCE_DIR} --z3 ${Z3_EXECUTABLE})
  set_tests_properties(proofs_gate PROPERTIES TIMEOUT 300)
endif()
