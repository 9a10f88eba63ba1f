// oleo: check $FILE
// exit: 1
// code: E210
// at: 9:7
// what: sin() with two arguments
model M
  Real x;
equation
  x = sin(time, 2);
end M;
