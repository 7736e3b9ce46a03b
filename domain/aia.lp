% The AIA reasoning rules 31-68 of "Modelling and Testing the Domain Knowledge of an
% Intentional Robot" (Gomez and Riley, 2017), section 2, with the resolutions of
% NOTES.md. Rule numbers are the document's, in parentheses.
%
% These rules sit on top of the ASP translation of an AL physical domain and of the
% Theory of Intentions (domain/ti.al): they use holds/2, occurs/2, impossible/2, step/1,
% the sorts physical_exogenous_action/1, physical_agent_action/1, agent_action/1,
% activity_name/1, possible_goal/1, the TI statics, the constant max_len, and the
% defeated_default/2 atoms of the domain's defaults. They name no fluent or action of
% a particular domain.
%
% The agent adds, at each step: the history obs(F,B,I), hpd(A,B,I), attempt(A,I); the
% recorded activities (activity_component/3, activity_length/2, activity_goal/2);
% current_step(k), explaining(k); step(0..n).
%
% CR-rules `name: head :+ body. [w@p]` are applied only to restore consistency, as few
% as possible, lexicographically by priority (higher first):
%   @4  diagnosis: unobserved exogenous actions (rule 39);
%   @3  the defaults, softly, at the current step (see the end of this file);
%   @2  futility of an activity or a goal (rules 52, 59);
%   @1  plan length (rule 62).
% Joint minimality would be wrong: declaring a goal futile (one application) would beat
% every plan of two or more actions.

% 2.3 Rules for past history and observations

% (31)
holds(F,0) :- obs(F,true,0).
-holds(F,0) :- obs(F,false,0).

% (32) Reality check.
:- current_step(I1), I <= I1, obs(F,false,I), holds(F,I).
:- current_step(I1), I <= I1, obs(F,true,I), -holds(F,I).

% (33)
occurs(A,I) :- current_step(I1), I < I1, hpd(A,true,I).
-occurs(A,I) :- current_step(I1), I < I1, hpd(A,false,I).

% (34) An attempted action occurs unless it is impossible.
occurs(AA,I) :- current_step(I1), I < I1, attempt(AA,I), not impossible(AA,I).
:- current_step(I1), I < I1, occurs(AA,I), agent_action(AA), not attempt(AA,I).

% (35) The controller selects one goal at a time, and only when nothing is active.
impossible(select(G),I) :- current_step(I1), I < I1, occurs(select(G1),I), possible_goal(G), G != G1.
impossible(select(G),I) :- current_step(I1), I < I1, holds(active_activity(AN),I), possible_goal(G).
impossible(select(G),I) :- current_step(I1), I < I1, holds(active_goal(G1),I), possible_goal(G).

% (36) Initial observations must be legal.
holds(current_action_index(AN,-1),0) :- activity_name(AN).
-holds(active_goal(G),0) :- possible_goal(G).
holds(next_available_name(1),0).

% (37) The agent always observes the results of its attempts.
observed_result(AA,I) :- current_step(I1), I <= I1, hpd(AA,B,I).
:- current_step(I1), I <= I1, attempt(AA,I), not observed_result(AA,I).

% (38) The agent always observes the actions of its controller.
:- current_step(I1), I < I1, occurs(select(G),I), not hpd(select(G),true,I).
:- current_step(I1), I < I1, occurs(abandon(G),I), not hpd(abandon(G),true,I).

% 2.4 Diagnosis of unexpected observations

% (39) CR-rule: an unobserved exogenous action may have occurred in the past.
r39(PEA,I1): occurs(PEA,I1) :+ current_step(I), explaining(I), I1 < I, step(I1),
    physical_exogenous_action(PEA). [1@4]

% (40)
unobserved(PEA,I1) :- current_step(I), explaining(I), I1 < I, occurs(PEA,I1),
    physical_exogenous_action(PEA), not hpd(PEA,true,I1).

% (41) Counting occurrences (NOTES.md: EX,IX, not EX alone).
number_unobserved(N,I) :- current_step(I), explaining(I), N = #count{ EX,IX : unobserved(EX,IX) }.

% explanation(N,I) is used by rules 43-68 but never defined by the document (NOTES.md).
% Here one call per step both interprets the observations and finds the intended action,
% so the explanation is this call's own diagnosis (its unobserved/2 atoms), and it exists
% exactly when the step is being interpreted. No rule uses N (rules 43+ write it `_`).
% NOTES.md's `explanation(N,I) :- current_step(I), number_unobserved(N,I).` gives the same
% answer sets, but it makes every intention depend on the #count of rule 41, an aggregate
% inside the recursive component of occurs/2 (future occurrences depend on the
% explanation, the count on past occurrences); this form keeps rule 41 a plain report.
explanation(diagnosis,I) :- current_step(I), explaining(I).

% 2.5 Rules for finding intended actions

% (42) Activities must be unique: not two names for one activity (NOTES.md). Only the
% activities active at the current step count. As the document writes it, the rule also
% forbids re-adopting the plan of a stopped activity, so a robot whose plan became
% futile, then possible again, would take a longer plan or, with a small max_len, give
% up a reachable goal (NOTES.md, gaps). A candidate is only made when no activity for
% its goal is in progress, so in this AIA the restricted rule never fires; it states the
% intent.
% The document's rule, `different_component(AN,AN1) :- activity_component(AN,K,AA),
% activity_component(AN1,K,AA1), AA != AA1.`, grounds one rule per pair of possible
% components of every pair of activities at every position (names² × max_len ×
% actions²: 40 thousand of the 110 thousand ground rules of a step in a corridor of 10
% rooms and 4 books). The four rules below derive the same different_component/2 atoms
% in every answer set: two activities with components at K differ there unless each
% has exactly one component at K and it is the same one. They ground names² × max_len ×
% actions rules.
component_at(AN,K) :- activity_component(AN,K,AA).
single_component_at(AN,K) :- component_at(AN,K), #count{ AA : activity_component(AN,K,AA) } = 1.
same_single_component(AN,AN1,K) :- activity_component(AN,K,AA), activity_component(AN1,K,AA),
    single_component_at(AN,K), single_component_at(AN1,K).
different_component(AN,AN1) :- component_at(AN,K), component_at(AN1,K), not same_single_component(AN,AN1,K).
identical_components(AN,AN1) :- activity_length(AN,L), activity_length(AN1,L), not different_component(AN,AN1).
identical_activities(AN,AN1) :- activity_goal(AN,G), activity_goal(AN1,G), identical_components(AN,AN1).
:- identical_activities(AN,AN1), AN != AN1, current_step(I), holds(active_activity(AN),I),
    holds(active_activity(AN1),I).

% (43) An active goal without an activity in progress for it. The document's
% -minor_goal(G) is default negation (NOTES.md), and so in 44, 45, 47, 48.
no_activity_for_goal(G,I) :- current_step(I), explanation(_,I), possible_goal(G), not minor_goal(G),
    holds(active_goal(G),I), -holds(in_progress_goal(G),I).

% (44) An active activity whose goal is not active.
no_goal_for_activity(AN,I) :- current_step(I), explanation(_,I), activity_name(AN), not minor_activity(AN),
    holds(active_activity(AN),I), activity_goal(AN,G), -holds(active_goal(G),I).

% (45) An active activity with an active goal.
active_goal_activity(AN,I) :- current_step(I), explanation(_,I), activity_name(AN), not minor_activity(AN),
    holds(in_progress_activity(AN),I).

% (46) The goal is reached or abandoned: finish.
intended_action(finish,I) :- current_step(I), explanation(_,I), no_goal_for_activity(AN,I).

% (47) Continue the activity in the future, as long as it is in progress.
occurs(AA,I1) :- current_step(I), explanation(_,I), I <= I1, activity_name(AN), not minor_activity(AN),
    active_goal_activity(AN,I), holds(in_progress_activity(AN),I1), holds(next_action(AN,AA),I1),
    agent_action(AA), not impossible(AA,I1).

% (48)
projected_success(AN,I) :- current_step(I), explanation(_,I), activity_name(AN), not minor_activity(AN),
    I < I1, holds(active_activity(AN),I1), activity_goal(AN,G), holds(G,I1).

% (49)
-projected_success(AN,I) :- current_step(I), explanation(_,I), activity_name(AN), not projected_success(AN,I).

% (50)
intended_action(AA,I) :- current_step(I), explanation(_,I), active_goal_activity(AN,I),
    holds(next_action(AN,AA),I), projected_success(AN,I).

% (51)
:- current_step(I), explanation(_,I), active_goal_activity(AN,I), -projected_success(AN,I),
    not futile_activity(AN,I).

% (52) CR-rule (the document's ±← is a CR-rule like 39, 59, 62).
r52(AN,I): futile_activity(AN,I) :+ current_step(I), explanation(_,I), active_goal_activity(AN,I),
    -projected_success(AN,I). [1@2]

% (53)
intended_action(stop(AN),I) :- current_step(I), explanation(_,I), active_goal_activity(AN,I),
    futile_activity(AN,I).

% (54)
candidate(AN,I) :- current_step(I), explanation(_,I), no_activity_for_goal(G,I),
    holds(next_available_name(AN),I).

% (55)
activity_goal(AN,G) :- current_step(I), explanation(_,I), no_activity_for_goal(G,I), candidate(AN,I).

% (56) Only one activity can start at a time.
impossible(start(AN),I) :- current_step(I), explanation(_,I), no_activity_for_goal(G,I), activity_goal(AN,G),
    occurs(start(AN1),I), AN != AN1.

% (57)
occurs(start(AN),I) :- current_step(I), explanation(_,I), no_activity_for_goal(G,I), candidate(AN,I),
    activity_goal(AN,G), not impossible(start(AN),I).

% (58)
:- current_step(I), explanation(_,I), no_activity_for_goal(G,I), occurs(start(AN),I),
    -projected_success(AN,I), not futile_goal(G,I).

% (59) CR-rule.
r59(G,I): futile_goal(G,I) :+ current_step(I), explanation(_,I), no_activity_for_goal(G,I),
    occurs(start(AN),I), -projected_success(AN,I). [1@2]

% (60)
intended_action(finish,I) :- current_step(I), explanation(_,I), no_activity_for_goal(G,I), futile_goal(G,I).

% (61)
some_action_occurred(I1) :- current_step(I), explanation(_,I), occurs(A,I1), I <= I1.

% (62) CR-rule: a minimal uninterrupted sequence of physical actions, at most max_len long.
r62(PAA,I1): occurs(PAA,I1) :+ current_step(I), explanation(_,I), no_activity_for_goal(G,I),
    candidate(AN,I), occurs(start(AN),I), I < I1, I1 - I <= max_len, step(I1),
    some_action_occurred(I1-1), physical_agent_action(PAA). [1@1]

% (63)
activity_component(AN,I1-I,PAA) :- current_step(I), explanation(_,I), I < I1, no_activity_for_goal(G,I),
    candidate(AN,I), occurs(start(AN),I), occurs(PAA,I1), physical_agent_action(PAA).

% (64) At most one component per position. The document's form, with two
% activity_component/3 literals and PAA1 != PAA2, grounds every ordered pair of
% possible components (max_len × actions²); the count is the same constraint.
:- current_step(I), explanation(_,I), no_activity_for_goal(G,I), candidate(AN,I),
    component_at(AN,K), #count{ PAA : activity_component(AN,K,PAA) } > 1.

% (65)
has_component(AN,K) :- current_step(I), explanation(_,I), no_activity_for_goal(G,I), candidate(AN,I),
    occurs(start(AN),I), activity_component(AN,K,C).

% (66)
activity_length(AN,K) :- current_step(I), explanation(_,I), no_activity_for_goal(G,I), candidate(AN,I),
    occurs(start(AN),I), has_component(AN,K), not has_component(AN,K+1).

% (67)
intended_action(start(AN),I) :- current_step(I), explanation(_,I), no_activity_for_goal(G,I), candidate(AN,I),
    occurs(start(AN),I), projected_success(AN,I).

% Nothing to do (NOTES.md, gaps): with neither an active goal nor an active activity
% (the goal was abandoned before an activity started, or it already held when it was
% selected), the intended action is to finish; rule 68 would otherwise leave no answer
% set.
active_goal_or_activity(I) :- current_step(I), holds(active_goal(G),I).
active_goal_or_activity(I) :- current_step(I), holds(active_activity(AN),I).
intended_action(finish,I) :- current_step(I), explanation(_,I), 0 < I, not active_goal_or_activity(I).

% 2.6 Automatic behaviour

% (68) The agent has an intention at every step after the first.
has_intention(I) :- intended_action(AA,I).
:- current_step(I), explanation(_,I), 0 < I, not has_intention(I).

% The defaults, softly, at the current step (NOTES.md, priority 3). The domain's
% translation derives defeated_default(D,I) when the condition of default D holds at I
% but its conclusion does not; each defeated default costs 1. For the robot's two
% defaults (library first, then office) a book in the library costs 0, in the office 1,
% elsewhere 2: of two diagnoses the one that keeps the books where the defaults put
% them wins (scenario 6: book2 went to the office, not to the kitchen).
:~ current_step(I), defeated_default(D,I). [1@3,D]
#defined defeated_default/2.

#show intended_action/2.
#show unobserved/2.
#show activity_component/3.
#show activity_length/2.
#show holds/2.
