% Modifications of facts and of atoms without rules are dropped.
f.
{ a }.
#heuristic f. [1, false]
#heuristic g. [1, true]
#heuristic a. [1, true]
