// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 1
// code: E005
// at: 10:3
// message: not supported yet
// what: `delay()` reaches the solver
model M
  Real x;
equation
  x = delay(time, 0.1);
end M;
