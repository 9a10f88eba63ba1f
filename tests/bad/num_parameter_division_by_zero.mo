// oleo: check $FILE
// exit: 2
// code: E301
// at: 8:22
// message: division by zero
// what: a parameter binding that divides by zero
model M
  parameter Real k = 1/0;
  Real x;
equation
  x = k;
end M;
