% Several modifiers on one atom, of different kinds and priorities.
1 { a; b; c } 2.
#heuristic a. [1, level]
#heuristic a. [5@1, level]
#heuristic a. [-1, sign]
#heuristic a. [1@2, sign]
#heuristic b. [2, level]
#heuristic b. [-1, sign]
#heuristic c. [3, factor]
#heuristic c. [4, init]
