% Equal priorities: the modification given last wins.
{ a; b }.
#heuristic a. [-1, sign]
#heuristic a. [1, sign]
#heuristic b. [1@4, sign]
#heuristic b. [-1@4, sign]
