% clingo 5.8.3 reports {q(1), t} (plus the dom facts) as an answer set; it is not a
% model: for Y = 2 the body of the second rule holds (no -q is true, so the #min is
% #sup > 1, and q(1) holds) and its head is q(2). `q(Y) ; q(2)` instead of the
% equivalent conditional head makes clingo agree. aspire: {dom(1) dom(2) q(1) q(2) t}.
% Found by the clingo differential (seed 1093096).
dom(1..2).
q(Y) ; q(Z) : dom(Z), Z > 1 :- dom(Y), #min { Z : -q(Z) } > 1, q(1).
-q(Y) ; q(1) :- dom(Y), t.
{t}.
