// oleo: check $FILE --param nosuch=1
// exit: 1
// code: E202
// at: --param nosuch:1:1
// message: nosuch
// what: --param of a parameter that does not exist
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
