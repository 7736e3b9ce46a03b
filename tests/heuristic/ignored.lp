% Without --heuristic=Domain the directives are ignored.
{ a }.
#heuristic a. [1, true]
