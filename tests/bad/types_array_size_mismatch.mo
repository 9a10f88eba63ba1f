// oleo: check $FILE
// exit: 1
// code: E201
// at: 7:25
// what: a 3-vector bound to a 2-vector
model M
  parameter Real v[3] = {1, 2};
  Real x;
equation
  x = v[1];
end M;
