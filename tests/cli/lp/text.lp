% What --text must print as a program: facts, rules, weight bodies, weak constraints
% with priorities and terms, externals, #project, show terms and signatures.
a. b :- a. {c;d}. e :- c, not d. :- e, d.
x(1..2). y(X) :- x(X), not z(X). z(2) :- c.
p ; q :- a.
s :- 2 #sum { 1,a: c; 2: d; 1: e }.
:~ c. [1@2, x]
:~ d, e. [3, y]
#minimize { 1,t : p; 2 : q }.
#show y/1. #show c/0. #show t(X) : x(X).
#external ext. #project c/0.
