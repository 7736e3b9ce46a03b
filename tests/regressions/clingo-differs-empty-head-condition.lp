% The one answer set is {q(1) q(2) r(1,1) s v((3,f(2)))}: dom/1 has no atoms, so the
% body condition of the third rule holds vacuously (q(1), then r(1,1)), the head
% condition of the second has no instances, and its head is `s`. clingo 5.8.3 leaves
% the second rule out of its ground program and reports the set without s.
% Found by the clingo differential (seed 1061831).
v((3,f(2))). q(| |3-3| - 2 |).
s ; q(Z) : dom(Z), not p(Z) :- r(1,1), q(2).
q(1) :- p(Z) : dom(Z), not r(Z,1). r(1,1) :- q(1).
