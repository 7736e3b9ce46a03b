#include "not-utf8.lp".
c.
