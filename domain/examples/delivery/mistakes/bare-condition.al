% The delivery domain of ../delivery.al with one mistake: a condition that is a bare variable.

% Sorts
sort town = {depot, mill, farm}.
sort truck = {truck1}.
sort parcel = {parcel1}.
sort thing = truck + parcel.

% The map: three roads, each one way written (the state constraint below makes them
% two-way).
static road(town, town).
road(depot, mill).
road(mill, farm).
road(depot, farm).
road(X, Y) if road(Y, X).

% Fluents
inertial at(thing, town).
inertial loaded(parcel, truck).
inertial blocked(town, town).

% Actions of the driver, and of the world
action drive(truck, town).
action load(truck, parcel).
action unload(truck, parcel).
exogenous exo_block(town, town).

% Causal laws
drive(T, X) causes at(T, X).
load(T, P) causes loaded(P, T).
unload(T, P) causes -loaded(P, T).
exo_block(X, Y) causes blocked(X, Y).

% State constraints: a thing is in one town; a loaded parcel goes with its truck; a
% blocked road is blocked both ways.
-at(O, Y) if at(O, X), X != Y.
at(P, X) if loaded(P, T), at(T, X).
blocked(X, Y) if blocked(Y, X).

% Executability conditions
impossible drive(T, X) if at(T, X).
impossible drive(T, Y) if at(T, X), -road(X, Y).
impossible drive(T, Y) if at(T, X), blocked(X, Y).
impossible load(T, P) if F.
impossible load(T, P) if at(T, X), at(P, Y), X != Y.
impossible unload(T, P) if -loaded(P, T).
impossible exo_block(X, Y) if -road(X, Y).
impossible exo_block(X, Y) if blocked(X, Y).

% A default: a road is open unless the driver knows otherwise.
-blocked(X, Y) if not blocked(X, Y).

% A defined fluent, for goals: a parcel is delivered when it is at the depot, unloaded.
defined delivered(parcel).
delivered(P) if at(P, depot), -loaded(P, truck1).
