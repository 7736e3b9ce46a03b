% The same choice with the levels the other way round.
1 { a; b; c } 1.
#heuristic a. [1, level]
#heuristic b. [2, level]
#heuristic c. [3, level]
