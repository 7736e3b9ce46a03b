% A small planning problem: move a block tower; plan actions are signed false until
% needed (the classic `[1, false]` on occurs), the goal is reached at the horizon.
#const n = 4.
time(1..n).
block(a;b;c).
init(on(a,b)). init(on(b,table)). init(on(c,table)).
goal(on(c,a)). goal(on(a,b)).
loc(table). loc(X) :- block(X).
{ occurs(move(X,Y),T) : block(X), loc(Y), X != Y } 1 :- time(T).
holds(F,0) :- init(F).
holds(on(X,Y),T) :- occurs(move(X,Y),T).
holds(on(X,Z),T) :- holds(on(X,Z),T-1), time(T), not moved(X,T).
moved(X,T) :- occurs(move(X,_),T).
:- occurs(move(X,Y),T), holds(on(Z,X),T-1).
:- occurs(move(X,Y),T), block(Y), holds(on(Z,Y),T-1).
:- goal(F), not holds(F,n).
#heuristic occurs(A,T). [1, false]
#show occurs/2.
