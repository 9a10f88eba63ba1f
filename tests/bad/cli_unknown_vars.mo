// oleo: simulate $FILE --out $OUT/r.csv --vars nosuch --quiet
// exit: 1
// code: E102
// at: none
// message: `nosuch` matches no variable
// what: --vars matching nothing
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
