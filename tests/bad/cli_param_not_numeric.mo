// oleo: simulate $FILE --out $OUT/r.csv --param k=abc
// exit: 1
// code: E102
// at: --param k:1:1
// message: unknown name `abc`
// what: a --param value that is not a number (read as an undeclared name)
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
