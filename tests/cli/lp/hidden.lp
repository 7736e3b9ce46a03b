% Hidden atoms, a shown term with a negative condition, a string and a tuple.
{ r ; q }. h :- r. #show x : not r. #show q/0. #show "s" : h. #show (1, q) : q.
