% The four-room domain of the trials of Gomez, Sridharan and Riley ("What do you
% really want to do? Representing and Reasoning with Intentional Actions on a Robot",
% ICAPS PlanRob 2018): the robot domain of domain/robot.al with rooms in a line
%
%     office2 - office1 - kitchen - library
%
% the library lockable, the robot rob1 and the books book1 and book2. Nature may move a
% book or lock the library (exogenous actions).

% Sorts
sort secure_room = {library}.
sort room = secure_room + {kitchen, office1, office2}.
sort robot = {rob1}.
sort book = {book1, book2}.
sort object = book.
sort thing = object + robot.

% Static relations
static next_to(room, room).
next_to(library, kitchen).
next_to(kitchen, office1).
next_to(office1, office2).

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

% The default: a book is not in the library unless the robot knows it is. The robot is
% there to tidy the books away, so a book whose place it lost is presumed out of place.
% The agent weighs defaults at the current step (domain/aia.lp, priority 3), between
% equally small diagnoses: a book that vanished is looked for in the other rooms, the
% nearest first, never presumed where the goal wants it. (The seed's defaults, library
% first, would make that presumption: with the trials' goal, the robot would finish
% believing the book had gone to the library by itself.)
-loc(O, library) if #book(O), not loc(O, library).
