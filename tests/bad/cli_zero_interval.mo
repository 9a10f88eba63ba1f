// oleo: simulate $FILE --out $OUT/r.csv --interval 0 --quiet
// exit: 1
// code: E901
// at: none
// what: an output interval of 0
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
