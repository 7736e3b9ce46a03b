% `b` is `not a` for the solver: a positive sign on `b` decides `a` false.
a :- not b.
b :- not a.
#heuristic b. [1, sign]
