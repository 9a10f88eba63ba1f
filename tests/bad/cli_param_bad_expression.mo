// oleo: check $FILE --param k=1+
// exit: 1
// code: E001
// at: --param k:1:3
// what: a --param value that is not an expression
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
