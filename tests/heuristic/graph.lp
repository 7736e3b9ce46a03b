% Atoms on positive cycles, one of them not head-cycle-free, for --dom-mod's scc, hcc
% and disj picks.
{ a; b; e }.
c :- d, e.
d :- c.
c :- a.
d :- b.
x ; y :- e.
x :- y.
y :- x.
