// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 2
// code: E302
// at: 12:3
// message: y = 1 / x
// what: 1/x with x = 0 at the start
model M
  Real x(start = 0, fixed = true);
  Real y;
equation
  der(x) = 1;
  y = 1/x;
end M;
