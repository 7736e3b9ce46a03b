sort s = {a}.
inertial p(sÿ).
