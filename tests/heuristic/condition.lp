% Conditions: `b` is true-signed while `a` holds; `c` while `b` does not.
{ a; b; c }.
#heuristic a. [3, true]
#heuristic b. [2, level]
#heuristic b : a. [2, sign]
#heuristic c : not b. [1, true]
