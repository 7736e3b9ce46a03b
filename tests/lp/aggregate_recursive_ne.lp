% A recursive non-monotone aggregate (`!=`) whose elements have conjunctive conditions.
% The answer set {q(b,a), q(b,b)} has the sum 3 (three distinct tuples);
% without the rules that derive a condition's atoms back from its auxiliary atom, the
% grounder's encoding let the minimality check pick that atom without its condition and
% rejected it (UNSATISFIABLE). The second rule has a count with two conditions per tuple.
dom(a; b).
q(a, a).
q(b, Y) :- #sum { 1, V, W : q(V, W), q(b, b) } != 1, dom(Y).
r(X) :- dom(X), #count { V : q(V, X), q(X, V) ; V : q(V, V), dom(X) } != 1.
