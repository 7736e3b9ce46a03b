% An unsatisfiable program.
a. :- a.
