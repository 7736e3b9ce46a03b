% Thirteen pigeons in twelve holes: unsatisfiable, and far beyond what a CDCL solver
% refutes in seconds, for the time-limit and signal cases.
p(1..13). h(1..12).
1 { in(P, H) : h(H) } 1 :- p(P).
:- in(P1, H), in(P2, H), P1 < P2.
