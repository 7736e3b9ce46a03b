% The conditions of condition.lp with `a` decided false: `b` (decided next, by its
% level) keeps the default sign, and then `c` is true-signed.
{ a; b; c }.
#heuristic a. [3, false]
#heuristic b. [2, level]
#heuristic b : a. [2, sign]
#heuristic c : not b. [1, true]
