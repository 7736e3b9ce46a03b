% A condition of several literals; `d` is signed only when `a`, `b` and not `c` hold.
{ a; b; c; d; e }.
#heuristic a. [4, true]
#heuristic b. [3, true]
#heuristic c. [2, false]
#heuristic d : a, b, not c. [1, sign]
#heuristic e : a, c. [1, sign]
