% `a` is tried first (level 3, true) but cannot hold: once it is false at the root
% the condition `not a` switches `b`'s sign to true, and `a`'s own `c` sign off.
{ a; b; c }.
:- a, not c.
:- a, c.
#heuristic a. [3, true]
#heuristic b : not a. [1, sign]
#heuristic c : a. [1, sign]
