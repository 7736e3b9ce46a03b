% b is used but never defined.
a :- b.
c.
