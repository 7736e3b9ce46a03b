% `true` and `false` are a level and a sign: `c` is decided first, true.
1 { a; b; c; d } 2.
#heuristic a. [1, false]
#heuristic b. [2, false]
#heuristic c. [3, true]
#heuristic d. [1, true]
