// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 2
// code: E302
// at: none
// what: fixed starts on two algebraically related variables
model M
  Real x(start = 1, fixed = true);
  Real y(start = 3, fixed = true);
equation
  der(x) = -x;
  y = 2*x;
end M;
