// oleo: check $FILE
// exit: 1
// code: E004
// at: 9:7
// what: a Real literal that is not finite
model M
  Real x;
equation
  x = 1e999;
end M;
