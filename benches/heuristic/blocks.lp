% Sequential blocks world planning: move one clear block per step onto the table or a
% clear block, so that the goal holds at the horizon t (a #const of the instance).
% Input: block(B), init(on(B,L)), goal(on(B,L)), #const t; L is a block or table.
time(1..t).
loc(table).
loc(B) :- block(B).
fluent(on(B,L)) :- block(B), loc(L), B != L.
action(move(B,L)) :- block(B), loc(L), B != L.

{ occurs(A,T) : action(A) } 1 :- time(T).

holds(F,0) :- init(F).
holds(on(B,L),T) :- occurs(move(B,L),T).
moved(B,T) :- occurs(move(B,_),T).
holds(on(B,L),T) :- holds(on(B,L),T-1), time(T), not moved(B,T).

% The moved block and the target are clear; no move onto the current place.
:- occurs(move(B,L),T), holds(on(_,B),T-1).
:- occurs(move(B,L),T), block(L), holds(on(_,L),T-1).
:- occurs(move(B,L),T), holds(on(B,L),T-1).

:- goal(F), not holds(F,t).

#show occurs/2.
