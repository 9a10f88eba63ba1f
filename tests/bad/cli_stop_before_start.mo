// oleo: simulate $FILE --out $OUT/r.csv --stop=-1 --quiet
// exit: 1
// code: E901
// at: none
// message: stop time > start time
// what: a stop time before the start
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
