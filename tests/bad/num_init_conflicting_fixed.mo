// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 2
// code: E302
// at: 11:29
// message: over-specified and disagree
// message: they give `y` = 2.0
// message: determined by: x = 1.0 (fixed start)
// what: fixed starts on two algebraically related variables that disagree: the redundant one is named at its `fixed = true`
model M
  Real x(start = 1, fixed = true);
  Real y(start = 3, fixed = true);
equation
  der(x) = -x;
  y = 2*x;
end M;
