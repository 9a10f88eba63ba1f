// oleo: check $FILE --param k
// exit: 1
// code: E901
// at: none
// message: NAME=VALUE
// what: --param without =VALUE
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
