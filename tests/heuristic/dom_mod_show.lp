% For --dom-mod=true,show: the shown atom is decided first, true.
1 { a; b; c } 1.
#show b/0.
#show c/0.
#heuristic c. [1, false]
