% A heuristic directive (applied with --heuristic=Domain, ignored without).
{ a }.
#heuristic a. [1, true]
