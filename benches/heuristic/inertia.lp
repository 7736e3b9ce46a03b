% Goal regression by inertia (the Potassco guide's planning heuristic): from the last
% step backwards, a fluent keeps at T-1 the value it has at T. The conditions switch as
% the values at T are decided.
#heuristic holds(F,T-1) : holds(F,T), time(T). [t-T+1, true]
#heuristic holds(F,T-1) : fluent(F), time(T), not holds(F,T). [t-T+1, false]
