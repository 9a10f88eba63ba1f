// oleo: check $FILE --param x=2
// exit: 1
// code: E208
// at: --param x:1:1
// message: parameter
// what: --param of a variable, not a parameter
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
