% What the robot of the four-room domain senses (the intentional agent; the traditional
% planner observes only what its actions touch): the observation model of the seed's
% robot (domain/robot.sensors.lp), evaluated by the world simulator on the TRUE state
% at each step I.
%
% After each step the robot observes its own location, for every book whether it is in
% the robot's room, and what it holds: the fluents of the trials' goal in its room. It
% never observes exogenous actions or locks directly. In the trials it is told the
% whole state at step 0. Whether its own attempted action happened is recorded by the
% agent loop itself.
%
% senses(F,I): at step I the robot observes the true value of fluent F.
senses(loc(R,L),I) :- robot(R), holds(loc(R,L),I).
senses(loc(O,L),I) :- book(O), robot(R), holds(loc(R,L),I).
senses(in_hand(R,O),I) :- robot(R), object(O), step(I).
