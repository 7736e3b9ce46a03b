% Higher levels are decided first, each false by default: the last one left is true.
1 { a; b; c } 1.
#heuristic a. [3, level]
#heuristic b. [2, level]
#heuristic c. [1, level]
