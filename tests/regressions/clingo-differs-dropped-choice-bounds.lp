% Unsatisfiable: for X = 1 the last rule's body holds (q(1) is a fact, the #max is 2)
% and `2 { p(1) } 2` cannot hold. clingo 5.8.3 drops that rule from its ground program
% and reports {dom(1) dom(2) q(1) q(2)}; without the first rule it says UNSATISFIABLE.
% Found by the clingo differential (seed 1082966).
dom(1..2).
q(1;2).
-p(Y) ; q(Z) : dom(Z), Z > 1 :- dom(X), dom(Y), p(Z) : dom(Z), Z != 2; not q(X).
2 { p(X) } 2 :- dom(X), q(X), #max { Z : q(Z) } > X.
