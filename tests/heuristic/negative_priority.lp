% A negative priority drops the directive (gringo's "heuristic directive ignored"):
% the sign of `a` stays true, `b` gets none.
{ a; b }.
#heuristic a. [1@0, sign]
#heuristic a. [-1@-5, sign]
#heuristic b. [1@-1, true]
