// oleo: check $FILE
// exit: 1
// code: E211
// at: 8:18
// message: --param m=VALUE
// what: a parameter without any value
model M
  parameter Real m;
  Real x;
equation
  x = m;
end M;
