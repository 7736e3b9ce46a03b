% `b` and `c` are both equivalent to `a` (one variable): `c` gets a variable of its own,
% decided first (level), false, and so `a` and `b` too.
{ a }.
b :- a.
c :- a.
#heuristic b. [1, sign]
#heuristic c. [1, false]
