// oleo: check $FILE
// exit: 1
// code: E104
// at: 8:8
// what: the same name declared twice
model M
  Real x;
  Real x;
equation
  x = 1;
end M;
