% The traditional planner: diagnosis of its history, and a shortest plan.
%
% These rules sit on top of the ASP translation of an AL physical domain (holds/2,
% occurs/2, impossible/2, step/1, the sorts physical_inertial_fluent/1,
% physical_agent_action/1, physical_exogenous_action/1). They name no fluent or action
% of a particular domain. The planner makes two kinds of call:
% - a diagnosis: its history obs(F,B,I) and attempt(A,I), now(N) (the current step),
%   step(0..N); the answer set gives what it believes true (holds) and false (-holds)
%   at N;
% - a plan: what it believes as obs(F,B,0), now(0), step(0..H), last(H), goal(I) (the
%   scenario's goal holds at I); H grows until a plan fits (crates/agent/src/tp).
%
% Unlike the intentional agent (domain/aia.lp) it knows no activities and no goal
% selection: it explains what it observed, then plans from what it believes now.
% Lexicographically by priority (higher first), as the agent's (domain/aia.lp):
%   @3  diagnosis: unobserved exogenous actions in the past, as few as possible (a
%       CR-rule);
%   @2  the domain's defaults, softly, at the current step (the same knowledge the
%       agent weighs between equally small diagnoses);
%   @1  plan length: actions from now on, as few as possible (a CR-rule).

% The initial state: what was observed; the domain's defaults place the rest at step 0
% through its translation (a completion by choice, the awareness axiom, would let the
% planner believe whatever makes its plan shortest: that the book is already there).
% What neither says stays unknown, and the planner does not believe it.
holds(F,0) :- obs(F,true,0).
-holds(F,0) :- obs(F,false,0).

% Observations are facts about the past: no belief may contradict them.
:- obs(F,true,I), -holds(F,I).
:- obs(F,false,I), holds(F,I).

% An attempted action happened unless it was impossible (AIA rule 34).
occurs(A,I) :- attempt(A,I), now(N), I < N, not impossible(A,I).

% Diagnosis: an unobserved exogenous action may have happened before now.
tp_diagnosis(E,I): occurs(E,I) :+ physical_exogenous_action(E), now(N), step(I), I < N. [1@3]

% The defaults, softly, at the current step: each defeated default costs 1.
:~ now(N), defeated_default(D,N). [1@2,D]
#defined defeated_default/2.

% Planning: from now on, one agent action per step at most, without gaps, the goal at
% the end, as few actions as possible.
tp_plan(A,I): occurs(A,I) :+ physical_agent_action(A), now(N), last(H), step(I), N <= I, I < H. [1@1]
:- occurs(A1,I), occurs(A2,I), A1 != A2, physical_agent_action(A1), physical_agent_action(A2).
tp_acted(I) :- occurs(A,I), physical_agent_action(A), now(N), N <= I.
:- tp_acted(I), now(N), N < I, not tp_acted(I-1).
:- last(H), not goal(H).

#defined attempt/2.
#defined last/1.
#defined goal/1.

#show holds/2.
#show -holds/2.
#show occurs/2.
