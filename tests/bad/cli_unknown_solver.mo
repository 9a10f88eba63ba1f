// oleo: simulate $FILE --out $OUT/r.csv --solver magic --quiet
// exit: 1
// code: E901
// at: none
// what: --solver that does not exist
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
