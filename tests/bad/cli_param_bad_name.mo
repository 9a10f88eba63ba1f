// oleo: check $FILE --param 3k=1
// exit: 1
// code: E901
// at: none
// what: a --param name that is not a name
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
