% The physical domain of the intentional robot, in AL: section 1.1 of
% "Modelling and Testing the Domain Knowledge of an Intentional Robot"
% (Gomez and Riley, 2017), line for line, with the resolutions of NOTES.md.
%
% Three rooms side by side (office, kitchen, library); the robot rob1 moves between
% neighbouring rooms, picks up and puts down books, and unlocks the library. Nature may
% move a book or lock the library (exogenous actions).
%
% Every declaration here is in the default layer, `physical`: the robot's fluents and
% actions are the physical fluents and actions of the Theory of Intentions (domain/ti.al).

% Sorts
sort secure_room = {library}.
sort room = secure_room + {kitchen, office}.
sort robot = {rob1}.
sort book = {book1, book2}.
sort object = book.
sort thing = object + robot.

% Static relations
static next_to(room, room).
next_to(library, kitchen).
next_to(kitchen, office).

% Inertial fluents
inertial loc(thing, room).
inertial in_hand(robot, object).
inertial locked(secure_room).

% Robot actions
action move(robot, room).
action pickup(robot, object).
action put_down(robot, object).
action unlock(robot, secure_room).

% Exogenous actions
exogenous exo_move(object, room).
exogenous exo_lock(secure_room).

% Causal laws
move(R, L) causes loc(R, L).
pickup(R, O) causes in_hand(R, O).
put_down(R, O) causes -in_hand(R, O).
unlock(R, L) causes -locked(L).
exo_lock(L) causes locked(L).
exo_move(O, L) causes loc(O, L).

% State constraints
next_to(L1, L2) if next_to(L2, L1).
-loc(T, L2) if loc(T, L1), L1 != L2.
loc(O, L) if loc(R, L), in_hand(R, O).
-in_hand(R, O1) if in_hand(R, O2), O1 != O2.

% Executability conditions
impossible move(R, L) if loc(R, L).
impossible move(R, L2) if loc(R, L1), -next_to(L1, L2).
impossible move(R, L2) if loc(R, L1), locked(L1).
impossible move(R, L) if locked(L).
impossible unlock(R, L) if -locked(L).
impossible unlock(R, L1) if loc(R, L2), -next_to(L2, L1), L2 != L1.
impossible put_down(R, O) if -in_hand(R, O).
impossible pickup(R, O1) if in_hand(R, O2).
impossible pickup(R, O) if loc(R, L1), loc(O, L2), L1 != L2.
impossible exo_move(O, L) if loc(O, L).
impossible exo_move(O, L) if locked(L).
impossible exo_move(O, L2) if loc(O, L1), locked(L1).
impossible exo_move(O, L) if in_hand(R, O).
impossible exo_lock(L) if locked(L).

% Defaults (they place the books at step 0; see NOTES.md)
loc(O, library) if #book(O), not -loc(O, library).
loc(O, office) if #book(O), -loc(O, library), not -loc(O, office).
% Ã
