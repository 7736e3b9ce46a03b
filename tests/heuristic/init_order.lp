% Initial activities order the decisions (no level, no sign): `a` then `b` are decided
% false first, so `c` is the one left (without them clingo's first model is `b`,
% aspire's `a`).
1 { a; b; c } 1.
#heuristic a. [30, init]
#heuristic b. [20, init]
#heuristic c. [10, init]
