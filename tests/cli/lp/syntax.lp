% A syntax error.
a :- .
