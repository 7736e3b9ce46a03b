% A path longer than 40 characters is cut in "Reading from".
a.
