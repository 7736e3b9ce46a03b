% A negative sign on an atom whose literal is the negation of another's: `b` stands
% for `not a`, so the sign is turned onto `a`.
a :- not b.
b :- not a.
#heuristic a. [-1, sign]
