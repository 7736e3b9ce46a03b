% A body pool splits the rule into two copies; the head's condition is recursive
% (through r), so each copy collects its disjunction per instance. Both copies once
% shared one instance domain, and the grounder panicked ("an element is accumulated
% only for a registered instance"). clingo: two answer sets, {v(1) r(1,2)} and
% {v(3) r(3,2)} over the facts.
dom(1..3).
q(1;3).
r(X,2) :- v(X).
v(Z) : dom(Z), not r(_,Z) :- dom(X), not r(_,Z) : p(Z); q((1;X)).
