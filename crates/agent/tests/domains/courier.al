% A courier: a van carries a parcel between a depot and a shop. A second physical
% domain for the Theory of Intentions, with no exogenous actions (so the library's
% physical_exogenous_action sort is empty here).

sort place = {depot, shop}.
sort van = {van1}.
sort parcel = {p1}.
sort item = van + parcel.

inertial at(item, place).
inertial loaded(van, parcel).

action drive(van, place).
action load(van, parcel).
action unload(van, parcel).

drive(V, P) causes at(V, P).
load(V, X) causes loaded(V, X).
unload(V, X) causes -loaded(V, X).

-at(T, P2) if at(T, P1), P1 != P2.
at(X, P) if loaded(V, X), at(V, P).

impossible drive(V, P) if at(V, P).
impossible load(V, X) if loaded(V, X).
impossible load(V, X) if at(V, P1), at(X, P2), P1 != P2.
impossible unload(V, X) if -loaded(V, X).
