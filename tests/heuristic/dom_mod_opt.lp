% For --dom-mod with pick opt: the minimize literals get the modifier.
{ a; b; c }.
:- not a, not b, not c.
#minimize { 3 : a; 2 : b; 1 : c }.
