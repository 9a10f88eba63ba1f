// oleo: check $FILE
// exit: 1
// code: E209
// at: 10:9
// what: a Real subscript
model M
  Real x[3];
  Real y;
equation
  y = x[1.5];
  x = {1, 2, 3};
end M;
