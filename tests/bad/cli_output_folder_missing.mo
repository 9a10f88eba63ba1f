// oleo: simulate $FILE --out $OUT/no/such/folder/r.csv --quiet
// exit: 1
// code: E902
// at: none
// what: an output path in a missing folder
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
