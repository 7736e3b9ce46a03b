% Pigeons in holes, one hole too few: unsatisfiable. A factor on the pigeons of the
% first row changes how conflicts bump their activity: the search differs, the answer
% does not.
#const n = 7.
pigeon(1..n). hole(1..n-1).
1 { in(P,H) : hole(H) } 1 :- pigeon(P).
:- in(P,H), in(Q,H), P < Q.
#heuristic in(1,H) : hole(H). [4, factor]
