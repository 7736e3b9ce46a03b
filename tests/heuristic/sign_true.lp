% A positive sign decides the atom true; the others keep the default sign (false).
{ a; b; c }.
#heuristic b. [1, sign]
