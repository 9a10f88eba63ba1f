// oleo: simulate $FILE --out $OUT/r.csv --stop soon
// exit: 1
// code: none
// at: none
// message: invalid value
// what: --stop that is not a number (clap's own error)
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
