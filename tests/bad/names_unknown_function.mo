// oleo: check $FILE
// exit: 1
// code: E101
// at: 9:7
// what: a call of a function that does not exist
model M
  Real x;
equation
  x = frobnicate(time);
end M;
