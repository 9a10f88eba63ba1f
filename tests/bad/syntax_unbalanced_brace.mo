// oleo: check $FILE
// exit: 1
// code: E001
// at: 7:30
// what: an array constructor without its `}`
model M
  parameter Real v[2] = {1, 2;
  Real x;
equation
  x = v[1];
end M;
