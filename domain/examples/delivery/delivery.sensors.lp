% What the driver senses at each step I, on the true state: the truck's town, for the
% parcel whether it is in the truck's town, what the truck carries, and whether each
% road out of the truck's town is blocked.
senses(at(T, X), I) :- truck(T), holds(at(T, X), I).
senses(at(P, X), I) :- parcel(P), truck(T), holds(at(T, X), I).
senses(loaded(P, T), I) :- parcel(P), truck(T), step(I).
senses(blocked(X, Y), I) :- truck(T), holds(at(T, X), I), road(X, Y).
