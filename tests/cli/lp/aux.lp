% An atom whose name starts with an underscore (hidden by --out-hide-aux).
_a. b. c(1).
