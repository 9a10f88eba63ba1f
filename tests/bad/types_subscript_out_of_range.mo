// oleo: check $FILE
// exit: 1
// code: E209
// at: 9:5
// what: x[4] of a 3-vector
model M
  Real x[3];
equation
  x[4] = 1;
  x[1:2] = {1, 2};
end M;
