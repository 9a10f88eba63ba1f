// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 2
// code: E302
// at: 11:3
// message: log(p)
// what: log of a negative parameter in an equation: the start cannot be evaluated
model M
  parameter Real p = -1;
  Real y;
equation
  y = log(p);
end M;
