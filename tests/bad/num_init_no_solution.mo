// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 2
// code: E302
// at: 10:3
// message: x ^ 2 + 1 = 0
// what: an algebraic equation without a real solution
model M
  Real x(start = 1);
equation
  x^2 + 1 = 0;
end M;
