// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 2
// code: E302
// at: 12:3
// message: singular
// what: structurally fine, numerically singular (parallel equations)
model M
  Real x;
  Real y;
equation
  x + y = 1;
  2*x + 2*y = 3;
end M;
