% Three-colouring of a cycle of four nodes. This file is the input of the
% `solve_file` example.
node(1..4).
edge(1,2). edge(2,3). edge(3,4). edge(4,1).
colour(red; green; blue).
{ assign(N, C) : colour(C) } = 1 :- node(N).
:- edge(N, M), assign(N, C), assign(M, C).
% Node 1 is red, node 2 green: the symmetric answers are cut down.
:- not assign(1, red).
:- not assign(2, green).
#show assign/2.
