% Of two signs on one atom the higher priority wins, whatever their order.
{ a; b }.
#heuristic a. [1@1, sign]
#heuristic a. [-1@2, sign]
#heuristic b. [-1@2, sign]
#heuristic b. [1@1, sign]
#heuristic b. [1@3, sign]
