// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 0
// code: none
// at: none
// warning: W202 9:43
// message: `p` = 2.0 (start)
// what: a `fixed = false` parameter that no initial equation determines: its start value is used, and named
model M
  parameter Real p(fixed = false, start = 2);
  Real x(start = 1, fixed = true);
equation
  der(x) = -p * x;
end M;
