% A heuristic directive (the domain heuristic is not yet implemented).
{ a }.
#heuristic a. [1, true]
