% Decide the actions first, and false: a plan uses only the moves it needs.
#heuristic occurs(A,T) : action(A), time(T). [1, false]
