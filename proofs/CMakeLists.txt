# proofs: the survey domain's generated SMT-LIB2 obligations and their CI gate
