// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 0
// code: none
// at: none
// warning: W203 12:29
// message: `y = 2.0 (fixed start)` is redundant
// message: determined by: x = 1.0 (fixed start)
// no-warning: W202
// what: a fixed start that the equations already determine and that agrees with them: dropped with a warning at the user's modifier
model M
  Real x(start = 1, fixed = true);
  Real y(start = 2, fixed = true);
equation
  der(x) = -x;
  y = 2*x;
end M;
